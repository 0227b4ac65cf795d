site_name: vc_traci
site_description: Virtually coupled metro trains under a HOCBF safety controller, as a plugin for Eclipse SUMO
docs_dir: docs
theme:
  name: mkdocs
nav:
  - Home: index.md
  - Running a scenario: running.md
  - Commands: cli.md
  - Configuration (vc.toml): configuration.md
  - Outputs: outputs.md
  - Your own TraCI loop: api.md
  - The model: model.md
  - Safety: safety.md
  - Movement authority and coupling: coupling.md
  - Capacity: capacity.md
  - Benchmarks: benchmarks.md
markdown_extensions:
  - tables
  - toc:
      permalink: true

<?xml version="1.0" encoding="UTF-8"?>
<!-- circuit: counter-clockwise loop, 3 entry branches, 1 exit (tools/make_circuit.py) -->
<nodes>
    <node id="X" x="2184.37" y="1500.00" type="rail_signal"/> <!-- s = 0 m, exit junction X (rerouter edge ends here) -->
    <node id="M1" x="2333.17" y="1516.37" type="rail_signal"/> <!-- s = 150 m, merge junction M1 -->
    <node id="M1b1" x="2452.03" y="1554.51" type="rail_signal"/> <!-- s = 275 m, block signal after M1 -->
    <node id="L1h" x="2561.98" y="1613.61" type="rail_signal"/> <!-- s = 400 m, home L1 -->
    <node id="L1x" x="2797.51" y="1880.37" type="rail_signal"/> <!-- s = 760 m, exit L1 -->
    <node id="L1xb1" x="2852.00" y="2033.94" type="rail_signal"/> <!-- s = 923 m, block signal after L1x -->
    <node id="L1xb2" x="2868.63" y="2196.03" type="rail_signal"/> <!-- s = 1087 m, block signal after L1x -->
    <node id="L2h" x="2846.48" y="2357.47" type="rail_signal"/> <!-- s = 1250 m, home L2 -->
    <node id="L2x" x="2670.05" y="2666.52" type="rail_signal"/> <!-- s = 1610 m, exit L2 -->
    <node id="L2xb1" x="2557.80" y="2757.87" type="rail_signal"/> <!-- s = 1755 m, block signal after L2x -->
    <node id="M2" x="2428.84" y="2823.58" type="rail_signal"/> <!-- s = 1900 m, merge junction M2 -->
    <node id="M2b1" x="2308.67" y="2857.35" type="rail_signal"/> <!-- s = 2025 m, block signal after M2 -->
    <node id="L3h" x="2184.37" y="2868.73" type="rail_signal"/> <!-- s = 2150 m, home L3 -->
    <node id="L3x" x="1840.74" y="2776.21" type="rail_signal"/> <!-- s = 2510 m, exit L3 -->
    <node id="L3xb1" x="1688.23" y="2655.76" type="rail_signal"/> <!-- s = 2705 m, block signal after L3x -->
    <node id="L4h" x="1575.73" y="2497.29" type="rail_signal"/> <!-- s = 2900 m, home L4 -->
    <node id="L4x" x="1500.89" y="2149.38" type="rail_signal"/> <!-- s = 3260 m, exit L4 -->
    <node id="L4xb1" x="1517.48" y="2030.69" type="rail_signal"/> <!-- s = 3380 m, block signal after L4x -->
    <node id="M3" x="1554.51" y="1916.71" type="rail_signal"/> <!-- s = 3500 m, merge junction M3 -->
    <node id="M3b1" x="1613.61" y="1806.76" type="rail_signal"/> <!-- s = 3625 m, block signal after M3 -->
    <node id="L5h" x="1691.69" y="1709.37" type="rail_signal"/> <!-- s = 3750 m, home L5 -->
    <node id="L5x" x="1996.80" y="1526.21" type="rail_signal"/> <!-- s = 4110 m, exit L5 -->
    <node id="E1s" x="1223.19" y="1187.15" type="dead_end"/> <!-- start of entry branch E1 -->
    <node id="E1x" x="1667.31" y="1286.09" type="rail_signal"/> <!-- exit E1 -->
    <node id="E1q" x="2057.74" y="1373.06" type="rail_signal"/> <!-- approach M1 (turnout starts) -->
    <node id="E2s" x="3536.21" y="2485.69" type="dead_end"/> <!-- start of entry branch E2 -->
    <node id="E2x" x="3111.23" y="2648.24" type="rail_signal"/> <!-- exit E2 -->
    <node id="E2q" x="2737.63" y="2791.13" type="rail_signal"/> <!-- approach M2 (turnout starts) -->
    <node id="E3s" x="1029.16" y="2948.42" type="dead_end"/> <!-- start of entry branch E3 -->
    <node id="E3x" x="1207.11" y="2529.66" type="rail_signal"/> <!-- exit E3 -->
    <node id="E3q" x="1363.55" y="2161.52" type="rail_signal"/> <!-- approach M3 (turnout starts) -->
    <node id="Xq" x="2484.37" y="1580.00" type="priority"/> <!-- end of exit turnout -->
    <node id="Xend" x="2784.37" y="1830.00" type="dead_end"/> <!-- exit, network end -->
</nodes>

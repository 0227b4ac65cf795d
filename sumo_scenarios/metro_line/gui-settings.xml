<?xml version="1.0" encoding="UTF-8"?>
<!-- sumo-gui view for `python -m vc_traci run sumo_scenarios/metro_line --gui`: zoomed on S01_E,
     vehicles in the colour vc_traci gives each convoy ("given/assigned color"), station names
     shown; vc_traci run also sets a 100 ms delay per step and makes the view follow the first
     convoy's leader, zoomed in. -->
<viewsettings>
    <scheme name="vc_traci">
        <vehicles vehicleMode="0" vehicleQuality="2" vehicle_minSize="1" vehicle_exaggeration="1"
                  showBlinker="false"/>
        <edges laneEdgeMode="0" laneShowBorders="true"/>
        <additionals addName_show="true" addName_size="40"/>
    </scheme>
</viewsettings>

<viewsettings>
    <scheme name="vc_traci">
        <vehicles vehicleMode="0" vehicleQuality="2" vehicle_minSize="1"/>
        <additionals addName_show="true" addName_size="40"/>
    </scheme>
</viewsettings>

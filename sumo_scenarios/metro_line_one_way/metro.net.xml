<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T17:08:43.312109+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="metro.nod.xml"/>
        <edge-files value="metro.edg.xml"/>
    </input>

    <output>
        <output-file value="metro.net.xml"/>
        <output.street-names value="false"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-internal-links value="false"/>
        <no-turnarounds value="true"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,12915.00,0.00" origBoundary="0.00,0.00,12915.00,0.00" projParameter="!"/>

    <edge id=":n01_0" function="internal">
        <lane id=":n01_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="455.00,0.00 455.00,0.00"/>
    </edge>
    <edge id=":n02_0" function="internal">
        <lane id=":n02_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="775.00,0.00 775.00,0.00"/>
    </edge>
    <edge id=":n03_0" function="internal">
        <lane id=":n03_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="1095.00,0.00 1095.00,0.00"/>
    </edge>
    <edge id=":n04_0" function="internal">
        <lane id=":n04_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="1455.00,0.00 1455.00,0.00"/>
    </edge>
    <edge id=":n05_0" function="internal">
        <lane id=":n05_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="1875.00,0.00 1875.00,0.00"/>
    </edge>
    <edge id=":n06_0" function="internal">
        <lane id=":n06_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="2295.00,0.00 2295.00,0.00"/>
    </edge>
    <edge id=":n07_0" function="internal">
        <lane id=":n07_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="2655.00,0.00 2655.00,0.00"/>
    </edge>
    <edge id=":n08_0" function="internal">
        <lane id=":n08_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="2955.00,0.00 2955.00,0.00"/>
    </edge>
    <edge id=":n09_0" function="internal">
        <lane id=":n09_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="3315.00,0.00 3315.00,0.00"/>
    </edge>
    <edge id=":n10_0" function="internal">
        <lane id=":n10_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="3662.00,0.00 3662.00,0.00"/>
    </edge>
    <edge id=":n11_0" function="internal">
        <lane id=":n11_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="4008.00,0.00 4008.00,0.00"/>
    </edge>
    <edge id=":n12_0" function="internal">
        <lane id=":n12_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="4355.00,0.00 4355.00,0.00"/>
    </edge>
    <edge id=":n13_0" function="internal">
        <lane id=":n13_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="4715.00,0.00 4715.00,0.00"/>
    </edge>
    <edge id=":n14_0" function="internal">
        <lane id=":n14_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="5060.00,0.00 5060.00,0.00"/>
    </edge>
    <edge id=":n15_0" function="internal">
        <lane id=":n15_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="5405.00,0.00 5405.00,0.00"/>
    </edge>
    <edge id=":n16_0" function="internal">
        <lane id=":n16_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="5765.00,0.00 5765.00,0.00"/>
    </edge>
    <edge id=":n17_0" function="internal">
        <lane id=":n17_0_0" index="0" allow="subway" speed="19.45" length="0.10" shape="6178.00,0.00 6178.00,0.00"/>
    </edge>
    <edge id=":n18_0" function="internal">
        <lane id=":n18_0_0" index="0" allow="subway" speed="16.67" length="0.10" shape="6592.00,0.00 6592.00,0.00"/>
    </edge>
    <edge id=":n19_0" function="internal">
        <lane id=":n19_0_0" index="0" allow="subway" speed="19.45" length="0.10" shape="6678.00,0.00 6678.00,0.00"/>
    </edge>
    <edge id=":n20_0" function="internal">
        <lane id=":n20_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="7005.00,0.00 7005.00,0.00"/>
    </edge>
    <edge id=":n21_0" function="internal">
        <lane id=":n21_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="7365.00,0.00 7365.00,0.00"/>
    </edge>
    <edge id=":n22_0" function="internal">
        <lane id=":n22_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="7805.00,0.00 7805.00,0.00"/>
    </edge>
    <edge id=":n23_0" function="internal">
        <lane id=":n23_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="8165.00,0.00 8165.00,0.00"/>
    </edge>
    <edge id=":n24_0" function="internal">
        <lane id=":n24_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="8635.00,0.00 8635.00,0.00"/>
    </edge>
    <edge id=":n25_0" function="internal">
        <lane id=":n25_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="9105.00,0.00 9105.00,0.00"/>
    </edge>
    <edge id=":n26_0" function="internal">
        <lane id=":n26_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="9465.00,0.00 9465.00,0.00"/>
    </edge>
    <edge id=":n27_0" function="internal">
        <lane id=":n27_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="9805.00,0.00 9805.00,0.00"/>
    </edge>
    <edge id=":n28_0" function="internal">
        <lane id=":n28_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="10165.00,0.00 10165.00,0.00"/>
    </edge>
    <edge id=":n29_0" function="internal">
        <lane id=":n29_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="10528.00,0.00 10528.00,0.00"/>
    </edge>
    <edge id=":n30_0" function="internal">
        <lane id=":n30_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="10892.00,0.00 10892.00,0.00"/>
    </edge>
    <edge id=":n31_0" function="internal">
        <lane id=":n31_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="11255.00,0.00 11255.00,0.00"/>
    </edge>
    <edge id=":n32_0" function="internal">
        <lane id=":n32_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="11615.00,0.00 11615.00,0.00"/>
    </edge>
    <edge id=":n33_0" function="internal">
        <lane id=":n33_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="11985.00,0.00 11985.00,0.00"/>
    </edge>
    <edge id=":n34_0" function="internal">
        <lane id=":n34_0_0" index="0" allow="subway" speed="16.66" length="0.10" shape="12300.00,0.00 12300.00,0.00"/>
    </edge>
    <edge id=":n35_0" function="internal">
        <lane id=":n35_0_0" index="0" allow="subway" speed="11.11" length="0.10" shape="12355.00,0.00 12355.00,0.00"/>
    </edge>
    <edge id=":n36_0" function="internal">
        <lane id=":n36_0_0" index="0" allow="subway" speed="11.11" length="0.10" shape="12715.00,0.00 12715.00,0.00"/>
    </edge>

    <edge id="e00_S01" from="n00" to="n01" priority="-1" spreadType="center">
        <lane id="e00_S01_0" index="0" allow="subway" speed="22.22" length="455.00" shape="0.00,0.00 455.00,0.00"/>
    </edge>
    <edge id="e01" from="n01" to="n02" priority="-1" spreadType="center">
        <lane id="e01_0" index="0" allow="subway" speed="22.22" length="320.00" shape="455.00,0.00 775.00,0.00"/>
    </edge>
    <edge id="e02" from="n02" to="n03" priority="-1" spreadType="center">
        <lane id="e02_0" index="0" allow="subway" speed="22.22" length="320.00" shape="775.00,0.00 1095.00,0.00"/>
    </edge>
    <edge id="e03_S02" from="n03" to="n04" priority="-1" spreadType="center">
        <lane id="e03_S02_0" index="0" allow="subway" speed="22.22" length="360.00" shape="1095.00,0.00 1455.00,0.00"/>
    </edge>
    <edge id="e04" from="n04" to="n05" priority="-1" spreadType="center">
        <lane id="e04_0" index="0" allow="subway" speed="22.22" length="420.00" shape="1455.00,0.00 1875.00,0.00"/>
    </edge>
    <edge id="e05" from="n05" to="n06" priority="-1" spreadType="center">
        <lane id="e05_0" index="0" allow="subway" speed="22.22" length="420.00" shape="1875.00,0.00 2295.00,0.00"/>
    </edge>
    <edge id="e06_S03" from="n06" to="n07" priority="-1" spreadType="center">
        <lane id="e06_S03_0" index="0" allow="subway" speed="22.22" length="360.00" shape="2295.00,0.00 2655.00,0.00"/>
    </edge>
    <edge id="e07" from="n07" to="n08" priority="-1" spreadType="center">
        <lane id="e07_0" index="0" allow="subway" speed="22.22" length="300.00" shape="2655.00,0.00 2955.00,0.00"/>
    </edge>
    <edge id="e08_S04" from="n08" to="n09" priority="-1" spreadType="center">
        <lane id="e08_S04_0" index="0" allow="subway" speed="22.22" length="360.00" shape="2955.00,0.00 3315.00,0.00"/>
    </edge>
    <edge id="e09" from="n09" to="n10" priority="-1" spreadType="center">
        <lane id="e09_0" index="0" allow="subway" speed="22.22" length="347.00" shape="3315.00,0.00 3662.00,0.00"/>
    </edge>
    <edge id="e10" from="n10" to="n11" priority="-1" spreadType="center">
        <lane id="e10_0" index="0" allow="subway" speed="22.22" length="346.00" shape="3662.00,0.00 4008.00,0.00"/>
    </edge>
    <edge id="e11" from="n11" to="n12" priority="-1" spreadType="center">
        <lane id="e11_0" index="0" allow="subway" speed="22.22" length="347.00" shape="4008.00,0.00 4355.00,0.00"/>
    </edge>
    <edge id="e12_S05" from="n12" to="n13" priority="-1" spreadType="center">
        <lane id="e12_S05_0" index="0" allow="subway" speed="22.22" length="360.00" shape="4355.00,0.00 4715.00,0.00"/>
    </edge>
    <edge id="e13" from="n13" to="n14" priority="-1" spreadType="center">
        <lane id="e13_0" index="0" allow="subway" speed="22.22" length="345.00" shape="4715.00,0.00 5060.00,0.00"/>
    </edge>
    <edge id="e14" from="n14" to="n15" priority="-1" spreadType="center">
        <lane id="e14_0" index="0" allow="subway" speed="22.22" length="345.00" shape="5060.00,0.00 5405.00,0.00"/>
    </edge>
    <edge id="e15_S06" from="n15" to="n16" priority="-1" spreadType="center">
        <lane id="e15_S06_0" index="0" allow="subway" speed="22.22" length="360.00" shape="5405.00,0.00 5765.00,0.00"/>
    </edge>
    <edge id="e16" from="n16" to="n17" priority="-1" spreadType="center">
        <lane id="e16_0" index="0" allow="subway" speed="22.22" length="413.00" shape="5765.00,0.00 6178.00,0.00"/>
    </edge>
    <edge id="e17" from="n17" to="n18" priority="-1" spreadType="center">
        <lane id="e17_0" index="0" allow="subway" speed="16.67" length="414.00" shape="6178.00,0.00 6592.00,0.00"/>
    </edge>
    <edge id="e18" from="n18" to="n19" priority="-1" spreadType="center">
        <lane id="e18_0" index="0" allow="subway" speed="16.67" length="86.00" shape="6592.00,0.00 6678.00,0.00"/>
    </edge>
    <edge id="e19" from="n19" to="n20" priority="-1" spreadType="center">
        <lane id="e19_0" index="0" allow="subway" speed="22.22" length="327.00" shape="6678.00,0.00 7005.00,0.00"/>
    </edge>
    <edge id="e20_S07" from="n20" to="n21" priority="-1" spreadType="center">
        <lane id="e20_S07_0" index="0" allow="subway" speed="22.22" length="360.00" shape="7005.00,0.00 7365.00,0.00"/>
    </edge>
    <edge id="e21" from="n21" to="n22" priority="-1" spreadType="center">
        <lane id="e21_0" index="0" allow="subway" speed="22.22" length="440.00" shape="7365.00,0.00 7805.00,0.00"/>
    </edge>
    <edge id="e22_S08" from="n22" to="n23" priority="-1" spreadType="center">
        <lane id="e22_S08_0" index="0" allow="subway" speed="22.22" length="360.00" shape="7805.00,0.00 8165.00,0.00"/>
    </edge>
    <edge id="e23" from="n23" to="n24" priority="-1" spreadType="center">
        <lane id="e23_0" index="0" allow="subway" speed="22.22" length="470.00" shape="8165.00,0.00 8635.00,0.00"/>
    </edge>
    <edge id="e24" from="n24" to="n25" priority="-1" spreadType="center">
        <lane id="e24_0" index="0" allow="subway" speed="22.22" length="470.00" shape="8635.00,0.00 9105.00,0.00"/>
    </edge>
    <edge id="e25_S09" from="n25" to="n26" priority="-1" spreadType="center">
        <lane id="e25_S09_0" index="0" allow="subway" speed="22.22" length="360.00" shape="9105.00,0.00 9465.00,0.00"/>
    </edge>
    <edge id="e26" from="n26" to="n27" priority="-1" spreadType="center">
        <lane id="e26_0" index="0" allow="subway" speed="22.22" length="340.00" shape="9465.00,0.00 9805.00,0.00"/>
    </edge>
    <edge id="e27_S10" from="n27" to="n28" priority="-1" spreadType="center">
        <lane id="e27_S10_0" index="0" allow="subway" speed="22.22" length="360.00" shape="9805.00,0.00 10165.00,0.00"/>
    </edge>
    <edge id="e28" from="n28" to="n29" priority="-1" spreadType="center">
        <lane id="e28_0" index="0" allow="subway" speed="22.22" length="363.00" shape="10165.00,0.00 10528.00,0.00"/>
    </edge>
    <edge id="e29" from="n29" to="n30" priority="-1" spreadType="center">
        <lane id="e29_0" index="0" allow="subway" speed="22.22" length="364.00" shape="10528.00,0.00 10892.00,0.00"/>
    </edge>
    <edge id="e30" from="n30" to="n31" priority="-1" spreadType="center">
        <lane id="e30_0" index="0" allow="subway" speed="22.22" length="363.00" shape="10892.00,0.00 11255.00,0.00"/>
    </edge>
    <edge id="e31_S11" from="n31" to="n32" priority="-1" spreadType="center">
        <lane id="e31_S11_0" index="0" allow="subway" speed="22.22" length="360.00" shape="11255.00,0.00 11615.00,0.00"/>
    </edge>
    <edge id="e32" from="n32" to="n33" priority="-1" spreadType="center">
        <lane id="e32_0" index="0" allow="subway" speed="22.22" length="370.00" shape="11615.00,0.00 11985.00,0.00"/>
    </edge>
    <edge id="e33" from="n33" to="n34" priority="-1" spreadType="center">
        <lane id="e33_0" index="0" allow="subway" speed="22.22" length="315.00" shape="11985.00,0.00 12300.00,0.00"/>
    </edge>
    <edge id="e34" from="n34" to="n35" priority="-1" spreadType="center">
        <lane id="e34_0" index="0" allow="subway" speed="11.11" length="55.00" shape="12300.00,0.00 12355.00,0.00"/>
    </edge>
    <edge id="e35_S12" from="n35" to="n36" priority="-1" spreadType="center">
        <lane id="e35_S12_0" index="0" allow="subway" speed="11.11" length="360.00" shape="12355.00,0.00 12715.00,0.00"/>
    </edge>
    <edge id="e36" from="n36" to="n37" priority="-1" spreadType="center">
        <lane id="e36_0" index="0" allow="subway" speed="11.11" length="200.00" shape="12715.00,0.00 12915.00,0.00"/>
    </edge>

    <junction id="n00" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,1.60 0.00,-1.60"/>
    <junction id="n01" type="rail_signal" x="455.00" y="0.00" incLanes="e00_S01_0" intLanes=":n01_0_0" shape="455.00,1.60 455.00,-1.60 455.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n02" type="rail_signal" x="775.00" y="0.00" incLanes="e01_0" intLanes=":n02_0_0" shape="775.00,1.60 775.00,-1.60 775.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n03" type="rail_signal" x="1095.00" y="0.00" incLanes="e02_0" intLanes=":n03_0_0" shape="1095.00,1.60 1095.00,-1.60 1095.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n04" type="rail_signal" x="1455.00" y="0.00" incLanes="e03_S02_0" intLanes=":n04_0_0" shape="1455.00,1.60 1455.00,-1.60 1455.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n05" type="rail_signal" x="1875.00" y="0.00" incLanes="e04_0" intLanes=":n05_0_0" shape="1875.00,1.60 1875.00,-1.60 1875.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n06" type="rail_signal" x="2295.00" y="0.00" incLanes="e05_0" intLanes=":n06_0_0" shape="2295.00,1.60 2295.00,-1.60 2295.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n07" type="rail_signal" x="2655.00" y="0.00" incLanes="e06_S03_0" intLanes=":n07_0_0" shape="2655.00,1.60 2655.00,-1.60 2655.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n08" type="rail_signal" x="2955.00" y="0.00" incLanes="e07_0" intLanes=":n08_0_0" shape="2955.00,1.60 2955.00,-1.60 2955.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n09" type="rail_signal" x="3315.00" y="0.00" incLanes="e08_S04_0" intLanes=":n09_0_0" shape="3315.00,1.60 3315.00,-1.60 3315.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n10" type="rail_signal" x="3662.00" y="0.00" incLanes="e09_0" intLanes=":n10_0_0" shape="3662.00,1.60 3662.00,-1.60 3662.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n11" type="rail_signal" x="4008.00" y="0.00" incLanes="e10_0" intLanes=":n11_0_0" shape="4008.00,1.60 4008.00,-1.60 4008.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n12" type="rail_signal" x="4355.00" y="0.00" incLanes="e11_0" intLanes=":n12_0_0" shape="4355.00,1.60 4355.00,-1.60 4355.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n13" type="rail_signal" x="4715.00" y="0.00" incLanes="e12_S05_0" intLanes=":n13_0_0" shape="4715.00,1.60 4715.00,-1.60 4715.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n14" type="rail_signal" x="5060.00" y="0.00" incLanes="e13_0" intLanes=":n14_0_0" shape="5060.00,1.60 5060.00,-1.60 5060.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n15" type="rail_signal" x="5405.00" y="0.00" incLanes="e14_0" intLanes=":n15_0_0" shape="5405.00,1.60 5405.00,-1.60 5405.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n16" type="rail_signal" x="5765.00" y="0.00" incLanes="e15_S06_0" intLanes=":n16_0_0" shape="5765.00,1.60 5765.00,-1.60 5765.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n17" type="rail_signal" x="6178.00" y="0.00" incLanes="e16_0" intLanes=":n17_0_0" shape="6178.00,1.60 6178.00,-1.60 6178.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n18" type="rail_signal" x="6592.00" y="0.00" incLanes="e17_0" intLanes=":n18_0_0" shape="6592.00,1.60 6592.00,-1.60 6592.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n19" type="priority" x="6678.00" y="0.00" incLanes="e18_0" intLanes=":n19_0_0" shape="6678.00,1.60 6678.00,-1.60 6678.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n20" type="rail_signal" x="7005.00" y="0.00" incLanes="e19_0" intLanes=":n20_0_0" shape="7005.00,1.60 7005.00,-1.60 7005.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n21" type="rail_signal" x="7365.00" y="0.00" incLanes="e20_S07_0" intLanes=":n21_0_0" shape="7365.00,1.60 7365.00,-1.60 7365.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n22" type="rail_signal" x="7805.00" y="0.00" incLanes="e21_0" intLanes=":n22_0_0" shape="7805.00,1.60 7805.00,-1.60 7805.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n23" type="rail_signal" x="8165.00" y="0.00" incLanes="e22_S08_0" intLanes=":n23_0_0" shape="8165.00,1.60 8165.00,-1.60 8165.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n24" type="rail_signal" x="8635.00" y="0.00" incLanes="e23_0" intLanes=":n24_0_0" shape="8635.00,1.60 8635.00,-1.60 8635.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n25" type="rail_signal" x="9105.00" y="0.00" incLanes="e24_0" intLanes=":n25_0_0" shape="9105.00,1.60 9105.00,-1.60 9105.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n26" type="rail_signal" x="9465.00" y="0.00" incLanes="e25_S09_0" intLanes=":n26_0_0" shape="9465.00,1.60 9465.00,-1.60 9465.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n27" type="rail_signal" x="9805.00" y="0.00" incLanes="e26_0" intLanes=":n27_0_0" shape="9805.00,1.60 9805.00,-1.60 9805.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n28" type="rail_signal" x="10165.00" y="0.00" incLanes="e27_S10_0" intLanes=":n28_0_0" shape="10165.00,1.60 10165.00,-1.60 10165.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n29" type="rail_signal" x="10528.00" y="0.00" incLanes="e28_0" intLanes=":n29_0_0" shape="10528.00,1.60 10528.00,-1.60 10528.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n30" type="rail_signal" x="10892.00" y="0.00" incLanes="e29_0" intLanes=":n30_0_0" shape="10892.00,1.60 10892.00,-1.60 10892.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n31" type="rail_signal" x="11255.00" y="0.00" incLanes="e30_0" intLanes=":n31_0_0" shape="11255.00,1.60 11255.00,-1.60 11255.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n32" type="rail_signal" x="11615.00" y="0.00" incLanes="e31_S11_0" intLanes=":n32_0_0" shape="11615.00,1.60 11615.00,-1.60 11615.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n33" type="rail_signal" x="11985.00" y="0.00" incLanes="e32_0" intLanes=":n33_0_0" shape="11985.00,1.60 11985.00,-1.60 11985.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n34" type="priority" x="12300.00" y="0.00" incLanes="e33_0" intLanes=":n34_0_0" shape="12300.00,1.60 12300.00,-1.60 12300.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n35" type="rail_signal" x="12355.00" y="0.00" incLanes="e34_0" intLanes=":n35_0_0" shape="12355.00,1.60 12355.00,-1.60 12355.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n36" type="rail_signal" x="12715.00" y="0.00" incLanes="e35_S12_0" intLanes=":n36_0_0" shape="12715.00,1.60 12715.00,-1.60 12715.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n37" type="dead_end" x="12915.00" y="0.00" incLanes="e36_0" intLanes="" shape="12915.00,-1.60 12915.00,1.60"/>

    <connection from="e00_S01" to="e01" fromLane="0" toLane="0" via=":n01_0_0" tl="n01" linkIndex="0" dir="s" state="O"/>
    <connection from="e01" to="e02" fromLane="0" toLane="0" via=":n02_0_0" tl="n02" linkIndex="0" dir="s" state="O"/>
    <connection from="e02" to="e03_S02" fromLane="0" toLane="0" via=":n03_0_0" tl="n03" linkIndex="0" dir="s" state="O"/>
    <connection from="e03_S02" to="e04" fromLane="0" toLane="0" via=":n04_0_0" tl="n04" linkIndex="0" dir="s" state="O"/>
    <connection from="e04" to="e05" fromLane="0" toLane="0" via=":n05_0_0" tl="n05" linkIndex="0" dir="s" state="O"/>
    <connection from="e05" to="e06_S03" fromLane="0" toLane="0" via=":n06_0_0" tl="n06" linkIndex="0" dir="s" state="O"/>
    <connection from="e06_S03" to="e07" fromLane="0" toLane="0" via=":n07_0_0" tl="n07" linkIndex="0" dir="s" state="O"/>
    <connection from="e07" to="e08_S04" fromLane="0" toLane="0" via=":n08_0_0" tl="n08" linkIndex="0" dir="s" state="O"/>
    <connection from="e08_S04" to="e09" fromLane="0" toLane="0" via=":n09_0_0" tl="n09" linkIndex="0" dir="s" state="O"/>
    <connection from="e09" to="e10" fromLane="0" toLane="0" via=":n10_0_0" tl="n10" linkIndex="0" dir="s" state="O"/>
    <connection from="e10" to="e11" fromLane="0" toLane="0" via=":n11_0_0" tl="n11" linkIndex="0" dir="s" state="O"/>
    <connection from="e11" to="e12_S05" fromLane="0" toLane="0" via=":n12_0_0" tl="n12" linkIndex="0" dir="s" state="O"/>
    <connection from="e12_S05" to="e13" fromLane="0" toLane="0" via=":n13_0_0" tl="n13" linkIndex="0" dir="s" state="O"/>
    <connection from="e13" to="e14" fromLane="0" toLane="0" via=":n14_0_0" tl="n14" linkIndex="0" dir="s" state="O"/>
    <connection from="e14" to="e15_S06" fromLane="0" toLane="0" via=":n15_0_0" tl="n15" linkIndex="0" dir="s" state="O"/>
    <connection from="e15_S06" to="e16" fromLane="0" toLane="0" via=":n16_0_0" tl="n16" linkIndex="0" dir="s" state="O"/>
    <connection from="e16" to="e17" fromLane="0" toLane="0" via=":n17_0_0" tl="n17" linkIndex="0" dir="s" state="O"/>
    <connection from="e17" to="e18" fromLane="0" toLane="0" via=":n18_0_0" tl="n18" linkIndex="0" dir="s" state="O"/>
    <connection from="e18" to="e19" fromLane="0" toLane="0" via=":n19_0_0" dir="s" state="M"/>
    <connection from="e19" to="e20_S07" fromLane="0" toLane="0" via=":n20_0_0" tl="n20" linkIndex="0" dir="s" state="O"/>
    <connection from="e20_S07" to="e21" fromLane="0" toLane="0" via=":n21_0_0" tl="n21" linkIndex="0" dir="s" state="O"/>
    <connection from="e21" to="e22_S08" fromLane="0" toLane="0" via=":n22_0_0" tl="n22" linkIndex="0" dir="s" state="O"/>
    <connection from="e22_S08" to="e23" fromLane="0" toLane="0" via=":n23_0_0" tl="n23" linkIndex="0" dir="s" state="O"/>
    <connection from="e23" to="e24" fromLane="0" toLane="0" via=":n24_0_0" tl="n24" linkIndex="0" dir="s" state="O"/>
    <connection from="e24" to="e25_S09" fromLane="0" toLane="0" via=":n25_0_0" tl="n25" linkIndex="0" dir="s" state="O"/>
    <connection from="e25_S09" to="e26" fromLane="0" toLane="0" via=":n26_0_0" tl="n26" linkIndex="0" dir="s" state="O"/>
    <connection from="e26" to="e27_S10" fromLane="0" toLane="0" via=":n27_0_0" tl="n27" linkIndex="0" dir="s" state="O"/>
    <connection from="e27_S10" to="e28" fromLane="0" toLane="0" via=":n28_0_0" tl="n28" linkIndex="0" dir="s" state="O"/>
    <connection from="e28" to="e29" fromLane="0" toLane="0" via=":n29_0_0" tl="n29" linkIndex="0" dir="s" state="O"/>
    <connection from="e29" to="e30" fromLane="0" toLane="0" via=":n30_0_0" tl="n30" linkIndex="0" dir="s" state="O"/>
    <connection from="e30" to="e31_S11" fromLane="0" toLane="0" via=":n31_0_0" tl="n31" linkIndex="0" dir="s" state="O"/>
    <connection from="e31_S11" to="e32" fromLane="0" toLane="0" via=":n32_0_0" tl="n32" linkIndex="0" dir="s" state="O"/>
    <connection from="e32" to="e33" fromLane="0" toLane="0" via=":n33_0_0" tl="n33" linkIndex="0" dir="s" state="O"/>
    <connection from="e33" to="e34" fromLane="0" toLane="0" via=":n34_0_0" dir="s" state="M"/>
    <connection from="e34" to="e35_S12" fromLane="0" toLane="0" via=":n35_0_0" tl="n35" linkIndex="0" dir="s" state="O"/>
    <connection from="e35_S12" to="e36" fromLane="0" toLane="0" via=":n36_0_0" tl="n36" linkIndex="0" dir="s" state="O"/>

    <connection from=":n01_0" to="e01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_0" to="e02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n03_0" to="e03_S02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n04_0" to="e04" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n05_0" to="e05" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n06_0" to="e06_S03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n07_0" to="e07" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n08_0" to="e08_S04" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n09_0" to="e09" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_0" to="e10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_0" to="e11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_0" to="e12_S05" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_0" to="e13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_0" to="e14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n15_0" to="e15_S06" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n16_0" to="e16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n17_0" to="e17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n18_0" to="e18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n19_0" to="e19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_0" to="e20_S07" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_0" to="e21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_0" to="e22_S08" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_0" to="e23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n24_0" to="e24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n25_0" to="e25_S09" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n26_0" to="e26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n27_0" to="e27_S10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n28_0" to="e28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n29_0" to="e29" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_0" to="e30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_0" to="e31_S11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_0" to="e32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33_0" to="e33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n34_0" to="e34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n35_0" to="e35_S12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n36_0" to="e36" fromLane="0" toLane="0" dir="s" state="M"/>

</net>

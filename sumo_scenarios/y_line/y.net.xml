<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T15:46:07.489991+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="y.nod.xml"/>
        <edge-files value="y.edg.xml"/>
    </input>

    <output>
        <output-file value="y.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,-100.00,10605.00,100.00" origBoundary="0.00,-100.00,10605.00,100.00" projParameter="!"/>

    <edge id=":J1_0" function="internal">
        <lane id=":J1_0_0" index="0" allow="subway" speed="19.45" length="11.17" shape="3590.68,-1.86 3593.76,-1.16 3596.14,-0.56 3598.52,-0.15 3601.66,0.00"/>
    </edge>
    <edge id=":J1_1" function="internal">
        <lane id=":J1_1_0" index="0" allow="subway" speed="19.45" length="11.17" shape="3590.68,1.86 3593.76,1.16 3596.14,0.56 3598.52,0.15 3601.66,0.00"/>
    </edge>
    <edge id=":J2_0" function="internal">
        <lane id=":J2_0_0" index="0" allow="subway" speed="19.45" length="9.61" shape="8098.30,0.00 8101.13,-0.14 8103.04,-0.52 8104.92,-1.13 8107.66,-1.92"/>
    </edge>
    <edge id=":J2_1" function="internal">
        <lane id=":J2_1_0" index="0" allow="subway" speed="19.45" length="9.61" shape="8098.30,0.00 8101.13,0.14 8103.04,0.52 8104.92,1.13 8107.66,1.92"/>
    </edge>
    <edge id=":nA01_0" function="internal">
        <lane id=":nA01_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="455.00,100.00 455.00,100.00"/>
    </edge>
    <edge id=":nA02_0" function="internal">
        <lane id=":nA02_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="800.00,100.00 800.00,100.00"/>
    </edge>
    <edge id=":nA03_0" function="internal">
        <lane id=":nA03_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="1095.00,100.00 1095.00,100.00"/>
    </edge>
    <edge id=":nA04_0" function="internal">
        <lane id=":nA04_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="1455.00,100.00 1455.00,100.00"/>
    </edge>
    <edge id=":nA05_0" function="internal">
        <lane id=":nA05_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="1875.00,100.00 1875.00,100.00"/>
    </edge>
    <edge id=":nA06_0" function="internal">
        <lane id=":nA06_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="2295.00,100.00 2295.00,100.00"/>
    </edge>
    <edge id=":nA07_0" function="internal">
        <lane id=":nA07_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="2655.00,100.00 2655.00,100.00"/>
    </edge>
    <edge id=":nA08_0" function="internal">
        <lane id=":nA08_0_0" index="0" allow="subway" speed="19.45" length="0.32" shape="3099.84,100.00 3099.94,100.00 3100.00,100.00 3100.06,99.99 3100.16,99.97"/>
    </edge>
    <edge id=":nB01_0" function="internal">
        <lane id=":nB01_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="1655.00,-100.00 1655.00,-100.00"/>
    </edge>
    <edge id=":nB02_0" function="internal">
        <lane id=":nB02_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="2000.00,-100.00 2000.00,-100.00"/>
    </edge>
    <edge id=":nB03_0" function="internal">
        <lane id=":nB03_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="2295.00,-100.00 2295.00,-100.00"/>
    </edge>
    <edge id=":nB04_0" function="internal">
        <lane id=":nB04_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="2655.00,-100.00 2655.00,-100.00"/>
    </edge>
    <edge id=":nB05_0" function="internal">
        <lane id=":nB05_0_0" index="0" allow="subway" speed="19.45" length="0.32" shape="3099.84,-100.00 3099.94,-100.00 3100.00,-100.00 3100.06,-99.99 3100.16,-99.97"/>
    </edge>
    <edge id=":nC01_0" function="internal">
        <lane id=":nC01_0_0" index="0" allow="subway" speed="19.45" length="0.39" shape="8499.81,99.95 8499.92,99.98 8500.00,99.99 8500.08,100.00 8500.20,100.00"/>
    </edge>
    <edge id=":nC02_0" function="internal">
        <lane id=":nC02_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="8895.00,100.00 8895.00,100.00"/>
    </edge>
    <edge id=":nC03_0" function="internal">
        <lane id=":nC03_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="9255.00,100.00 9255.00,100.00"/>
    </edge>
    <edge id=":nC04_0" function="internal">
        <lane id=":nC04_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="9650.00,100.00 9650.00,100.00"/>
    </edge>
    <edge id=":nC05_0" function="internal">
        <lane id=":nC05_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="10045.00,100.00 10045.00,100.00"/>
    </edge>
    <edge id=":nC06_0" function="internal">
        <lane id=":nC06_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="10405.00,100.00 10405.00,100.00"/>
    </edge>
    <edge id=":nD01_0" function="internal">
        <lane id=":nD01_0_0" index="0" allow="subway" speed="19.45" length="0.39" shape="8499.81,-99.95 8499.92,-99.98 8500.00,-99.99 8500.08,-100.00 8500.20,-100.00"/>
    </edge>
    <edge id=":nD02_0" function="internal">
        <lane id=":nD02_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="8895.00,-100.00 8895.00,-100.00"/>
    </edge>
    <edge id=":nD03_0" function="internal">
        <lane id=":nD03_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="9255.00,-100.00 9255.00,-100.00"/>
    </edge>
    <edge id=":nD04_0" function="internal">
        <lane id=":nD04_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="9650.00,-100.00 9650.00,-100.00"/>
    </edge>
    <edge id=":nD05_0" function="internal">
        <lane id=":nD05_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="10045.00,-100.00 10045.00,-100.00"/>
    </edge>
    <edge id=":nD06_0" function="internal">
        <lane id=":nD06_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="10405.00,-100.00 10405.00,-100.00"/>
    </edge>
    <edge id=":nT01_0" function="internal">
        <lane id=":nT01_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="3955.00,0.00 3955.00,0.00"/>
    </edge>
    <edge id=":nT02_0" function="internal">
        <lane id=":nT02_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="4315.00,0.00 4315.00,0.00"/>
    </edge>
    <edge id=":nT03_0" function="internal">
        <lane id=":nT03_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="4700.00,0.00 4700.00,0.00"/>
    </edge>
    <edge id=":nT04_0" function="internal">
        <lane id=":nT04_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="5095.00,0.00 5095.00,0.00"/>
    </edge>
    <edge id=":nT05_0" function="internal">
        <lane id=":nT05_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="5455.00,0.00 5455.00,0.00"/>
    </edge>
    <edge id=":nT06_0" function="internal">
        <lane id=":nT06_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="5855.00,0.00 5855.00,0.00"/>
    </edge>
    <edge id=":nT07_0" function="internal">
        <lane id=":nT07_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="6255.00,0.00 6255.00,0.00"/>
    </edge>
    <edge id=":nT08_0" function="internal">
        <lane id=":nT08_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="6615.00,0.00 6615.00,0.00"/>
    </edge>
    <edge id=":nT09_0" function="internal">
        <lane id=":nT09_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="7000.00,0.00 7000.00,0.00"/>
    </edge>
    <edge id=":nT10_0" function="internal">
        <lane id=":nT10_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="7395.00,0.00 7395.00,0.00"/>
    </edge>
    <edge id=":nT11_0" function="internal">
        <lane id=":nT11_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="7755.00,0.00 7755.00,0.00"/>
    </edge>

    <edge id="a00_A1" from="nA00" to="nA01" priority="-1" spreadType="center">
        <lane id="a00_A1_0" index="0" allow="subway" speed="22.22" length="455.00" shape="0.00,100.00 455.00,100.00"/>
    </edge>
    <edge id="a01" from="nA01" to="nA02" priority="-1" spreadType="center">
        <lane id="a01_0" index="0" allow="subway" speed="22.22" length="345.00" shape="455.00,100.00 800.00,100.00"/>
    </edge>
    <edge id="a02" from="nA02" to="nA03" priority="-1" spreadType="center">
        <lane id="a02_0" index="0" allow="subway" speed="22.22" length="295.00" shape="800.00,100.00 1095.00,100.00"/>
    </edge>
    <edge id="a03_A2" from="nA03" to="nA04" priority="-1" spreadType="center">
        <lane id="a03_A2_0" index="0" allow="subway" speed="22.22" length="360.00" shape="1095.00,100.00 1455.00,100.00"/>
    </edge>
    <edge id="a04" from="nA04" to="nA05" priority="-1" spreadType="center">
        <lane id="a04_0" index="0" allow="subway" speed="22.22" length="420.00" shape="1455.00,100.00 1875.00,100.00"/>
    </edge>
    <edge id="a05" from="nA05" to="nA06" priority="-1" spreadType="center">
        <lane id="a05_0" index="0" allow="subway" speed="22.22" length="420.00" shape="1875.00,100.00 2295.00,100.00"/>
    </edge>
    <edge id="a06_A3" from="nA06" to="nA07" priority="-1" spreadType="center">
        <lane id="a06_A3_0" index="0" allow="subway" speed="22.22" length="360.00" shape="2295.00,100.00 2655.00,100.00"/>
    </edge>
    <edge id="a07" from="nA07" to="nA08" priority="-1" spreadType="center">
        <lane id="a07_0" index="0" allow="subway" speed="22.22" length="444.84" shape="2655.00,100.00 3099.84,100.00"/>
    </edge>
    <edge id="a08" from="nA08" to="J1" priority="-1" spreadType="center" length="500.00">
        <lane id="a08_0" index="0" allow="subway" speed="16.67" length="500.00" shape="3100.16,99.97 3590.68,1.86"/>
    </edge>
    <edge id="b00_B1" from="nB00" to="nB01" priority="-1" spreadType="center">
        <lane id="b00_B1_0" index="0" allow="subway" speed="22.22" length="455.00" shape="1200.00,-100.00 1655.00,-100.00"/>
    </edge>
    <edge id="b01" from="nB01" to="nB02" priority="-1" spreadType="center">
        <lane id="b01_0" index="0" allow="subway" speed="22.22" length="345.00" shape="1655.00,-100.00 2000.00,-100.00"/>
    </edge>
    <edge id="b02" from="nB02" to="nB03" priority="-1" spreadType="center">
        <lane id="b02_0" index="0" allow="subway" speed="22.22" length="295.00" shape="2000.00,-100.00 2295.00,-100.00"/>
    </edge>
    <edge id="b03_B2" from="nB03" to="nB04" priority="-1" spreadType="center">
        <lane id="b03_B2_0" index="0" allow="subway" speed="22.22" length="360.00" shape="2295.00,-100.00 2655.00,-100.00"/>
    </edge>
    <edge id="b04" from="nB04" to="nB05" priority="-1" spreadType="center">
        <lane id="b04_0" index="0" allow="subway" speed="22.22" length="444.84" shape="2655.00,-100.00 3099.84,-100.00"/>
    </edge>
    <edge id="b05" from="nB05" to="J1" priority="-1" spreadType="center" length="500.00">
        <lane id="b05_0" index="0" allow="subway" speed="16.67" length="500.00" shape="3100.16,-99.97 3590.68,-1.86"/>
    </edge>
    <edge id="c00" from="J2" to="nC01" priority="-1" spreadType="center" length="400.00">
        <lane id="c00_0" index="0" allow="subway" speed="16.67" length="400.00" shape="8107.66,1.92 8499.81,99.95"/>
    </edge>
    <edge id="c01" from="nC01" to="nC02" priority="-1" spreadType="center">
        <lane id="c01_0" index="0" allow="subway" speed="22.22" length="394.80" shape="8500.20,100.00 8895.00,100.00"/>
    </edge>
    <edge id="c02_C1" from="nC02" to="nC03" priority="-1" spreadType="center">
        <lane id="c02_C1_0" index="0" allow="subway" speed="22.22" length="360.00" shape="8895.00,100.00 9255.00,100.00"/>
    </edge>
    <edge id="c03" from="nC03" to="nC04" priority="-1" spreadType="center">
        <lane id="c03_0" index="0" allow="subway" speed="22.22" length="395.00" shape="9255.00,100.00 9650.00,100.00"/>
    </edge>
    <edge id="c04" from="nC04" to="nC05" priority="-1" spreadType="center">
        <lane id="c04_0" index="0" allow="subway" speed="22.22" length="395.00" shape="9650.00,100.00 10045.00,100.00"/>
    </edge>
    <edge id="c05_C2" from="nC05" to="nC06" priority="-1" spreadType="center">
        <lane id="c05_C2_0" index="0" allow="subway" speed="22.22" length="360.00" shape="10045.00,100.00 10405.00,100.00"/>
    </edge>
    <edge id="c06" from="nC06" to="nC07" priority="-1" spreadType="center">
        <lane id="c06_0" index="0" allow="subway" speed="22.22" length="200.00" shape="10405.00,100.00 10605.00,100.00"/>
    </edge>
    <edge id="d00" from="J2" to="nD01" priority="-1" spreadType="center" length="400.00">
        <lane id="d00_0" index="0" allow="subway" speed="16.67" length="400.00" shape="8107.66,-1.92 8499.81,-99.95"/>
    </edge>
    <edge id="d01" from="nD01" to="nD02" priority="-1" spreadType="center">
        <lane id="d01_0" index="0" allow="subway" speed="22.22" length="394.80" shape="8500.20,-100.00 8895.00,-100.00"/>
    </edge>
    <edge id="d02_D1" from="nD02" to="nD03" priority="-1" spreadType="center">
        <lane id="d02_D1_0" index="0" allow="subway" speed="22.22" length="360.00" shape="8895.00,-100.00 9255.00,-100.00"/>
    </edge>
    <edge id="d03" from="nD03" to="nD04" priority="-1" spreadType="center">
        <lane id="d03_0" index="0" allow="subway" speed="22.22" length="395.00" shape="9255.00,-100.00 9650.00,-100.00"/>
    </edge>
    <edge id="d04" from="nD04" to="nD05" priority="-1" spreadType="center">
        <lane id="d04_0" index="0" allow="subway" speed="22.22" length="395.00" shape="9650.00,-100.00 10045.00,-100.00"/>
    </edge>
    <edge id="d05_D2" from="nD05" to="nD06" priority="-1" spreadType="center">
        <lane id="d05_D2_0" index="0" allow="subway" speed="22.22" length="360.00" shape="10045.00,-100.00 10405.00,-100.00"/>
    </edge>
    <edge id="d06" from="nD06" to="nD07" priority="-1" spreadType="center">
        <lane id="d06_0" index="0" allow="subway" speed="22.22" length="200.00" shape="10405.00,-100.00 10605.00,-100.00"/>
    </edge>
    <edge id="t00" from="J1" to="nT01" priority="-1" spreadType="center">
        <lane id="t00_0" index="0" allow="subway" speed="22.22" length="353.34" shape="3601.66,0.00 3955.00,0.00"/>
    </edge>
    <edge id="t01_T1" from="nT01" to="nT02" priority="-1" spreadType="center">
        <lane id="t01_T1_0" index="0" allow="subway" speed="22.22" length="360.00" shape="3955.00,0.00 4315.00,0.00"/>
    </edge>
    <edge id="t02" from="nT02" to="nT03" priority="-1" spreadType="center">
        <lane id="t02_0" index="0" allow="subway" speed="22.22" length="385.00" shape="4315.00,0.00 4700.00,0.00"/>
    </edge>
    <edge id="t03" from="nT03" to="nT04" priority="-1" spreadType="center">
        <lane id="t03_0" index="0" allow="subway" speed="22.22" length="395.00" shape="4700.00,0.00 5095.00,0.00"/>
    </edge>
    <edge id="t04_T2" from="nT04" to="nT05" priority="-1" spreadType="center">
        <lane id="t04_T2_0" index="0" allow="subway" speed="22.22" length="360.00" shape="5095.00,0.00 5455.00,0.00"/>
    </edge>
    <edge id="t05" from="nT05" to="nT06" priority="-1" spreadType="center">
        <lane id="t05_0" index="0" allow="subway" speed="22.22" length="400.00" shape="5455.00,0.00 5855.00,0.00"/>
    </edge>
    <edge id="t06" from="nT06" to="nT07" priority="-1" spreadType="center">
        <lane id="t06_0" index="0" allow="subway" speed="22.22" length="400.00" shape="5855.00,0.00 6255.00,0.00"/>
    </edge>
    <edge id="t07_T3" from="nT07" to="nT08" priority="-1" spreadType="center">
        <lane id="t07_T3_0" index="0" allow="subway" speed="22.22" length="360.00" shape="6255.00,0.00 6615.00,0.00"/>
    </edge>
    <edge id="t08" from="nT08" to="nT09" priority="-1" spreadType="center">
        <lane id="t08_0" index="0" allow="subway" speed="22.22" length="385.00" shape="6615.00,0.00 7000.00,0.00"/>
    </edge>
    <edge id="t09" from="nT09" to="nT10" priority="-1" spreadType="center">
        <lane id="t09_0" index="0" allow="subway" speed="22.22" length="395.00" shape="7000.00,0.00 7395.00,0.00"/>
    </edge>
    <edge id="t10_T4" from="nT10" to="nT11" priority="-1" spreadType="center">
        <lane id="t10_T4_0" index="0" allow="subway" speed="22.22" length="360.00" shape="7395.00,0.00 7755.00,0.00"/>
    </edge>
    <edge id="t11" from="nT11" to="J2" priority="-1" spreadType="center">
        <lane id="t11_0" index="0" allow="subway" speed="22.22" length="343.30" shape="7755.00,0.00 8098.30,0.00"/>
    </edge>

    <junction id="J1" type="rail_signal" x="3600.00" y="0.00" incLanes="b05_0 a08_0" intLanes=":J1_0_0 :J1_1_0" shape="3601.66,1.60 3601.66,-1.60 3599.36,-1.66 3597.67,-1.84 3596.29,-2.12 3594.92,-2.49 3593.25,-2.93 3591.00,-3.43 3590.37,-0.29 3590.37,0.29 3591.00,3.43 3593.25,2.93 3594.92,2.49 3596.29,2.12 3597.67,1.84 3599.36,1.66">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="J2" type="rail_signal" x="8100.00" y="0.00" incLanes="t11_0" intLanes=":J2_0_0 :J2_1_0" shape="8107.28,3.47 8108.05,0.36 8108.05,-0.36 8107.28,-3.47 8103.99,-2.49 8102.84,-2.12 8101.68,-1.84 8100.25,-1.66 8098.30,-1.60 8098.30,1.60 8101.68,1.84 8102.84,2.12 8103.99,2.49 8105.39,2.94">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="nA00" type="dead_end" x="0.00" y="100.00" incLanes="" intLanes="" shape="0.00,101.60 0.00,98.40"/>
    <junction id="nA01" type="rail_signal" x="455.00" y="100.00" incLanes="a00_A1_0" intLanes=":nA01_0_0" shape="455.00,101.60 455.00,98.40 455.00,101.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nA02" type="rail_signal" x="800.00" y="100.00" incLanes="a01_0" intLanes=":nA02_0_0" shape="800.00,101.60 800.00,98.40 800.00,101.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nA03" type="rail_signal" x="1095.00" y="100.00" incLanes="a02_0" intLanes=":nA03_0_0" shape="1095.00,101.60 1095.00,98.40 1095.00,101.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nA04" type="rail_signal" x="1455.00" y="100.00" incLanes="a03_A2_0" intLanes=":nA04_0_0" shape="1455.00,101.60 1455.00,98.40 1455.00,101.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nA05" type="rail_signal" x="1875.00" y="100.00" incLanes="a04_0" intLanes=":nA05_0_0" shape="1875.00,101.60 1875.00,98.40 1875.00,101.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nA06" type="rail_signal" x="2295.00" y="100.00" incLanes="a05_0" intLanes=":nA06_0_0" shape="2295.00,101.60 2295.00,98.40 2295.00,101.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nA07" type="rail_signal" x="2655.00" y="100.00" incLanes="a06_A3_0" intLanes=":nA07_0_0" shape="2655.00,101.60 2655.00,98.40 2655.00,101.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nA08" type="rail_signal" x="3100.00" y="100.00" incLanes="a07_0" intLanes=":nA08_0_0" shape="3100.47,101.54 3099.84,98.40 3099.84,101.60 3100.08,101.60 3100.16,101.59 3100.24,101.58 3100.34,101.56">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nB00" type="dead_end" x="1200.00" y="-100.00" incLanes="" intLanes="" shape="1200.00,-98.40 1200.00,-101.60"/>
    <junction id="nB01" type="rail_signal" x="1655.00" y="-100.00" incLanes="b00_B1_0" intLanes=":nB01_0_0" shape="1655.00,-98.40 1655.00,-101.60 1655.00,-98.40">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nB02" type="rail_signal" x="2000.00" y="-100.00" incLanes="b01_0" intLanes=":nB02_0_0" shape="2000.00,-98.40 2000.00,-101.60 2000.00,-98.40">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nB03" type="rail_signal" x="2295.00" y="-100.00" incLanes="b02_0" intLanes=":nB03_0_0" shape="2295.00,-98.40 2295.00,-101.60 2295.00,-98.40">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nB04" type="rail_signal" x="2655.00" y="-100.00" incLanes="b03_B2_0" intLanes=":nB04_0_0" shape="2655.00,-98.40 2655.00,-101.60 2655.00,-98.40">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nB05" type="rail_signal" x="3100.00" y="-100.00" incLanes="b04_0" intLanes=":nB05_0_0" shape="3099.84,-98.40 3100.47,-101.54 3100.24,-101.58 3100.16,-101.59 3100.08,-101.60 3099.98,-101.60 3099.84,-101.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nC01" type="rail_signal" x="8500.00" y="100.00" incLanes="c00_0" intLanes=":nC01_0_0" shape="8500.20,101.60 8500.20,98.40 8499.42,101.50 8499.70,101.57 8499.80,101.59 8499.91,101.60 8500.03,101.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nC02" type="rail_signal" x="8895.00" y="100.00" incLanes="c01_0" intLanes=":nC02_0_0" shape="8895.00,101.60 8895.00,98.40 8895.00,101.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nC03" type="rail_signal" x="9255.00" y="100.00" incLanes="c02_C1_0" intLanes=":nC03_0_0" shape="9255.00,101.60 9255.00,98.40 9255.00,101.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nC04" type="rail_signal" x="9650.00" y="100.00" incLanes="c03_0" intLanes=":nC04_0_0" shape="9650.00,101.60 9650.00,98.40 9650.00,101.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nC05" type="rail_signal" x="10045.00" y="100.00" incLanes="c04_0" intLanes=":nC05_0_0" shape="10045.00,101.60 10045.00,98.40 10045.00,101.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nC06" type="rail_signal" x="10405.00" y="100.00" incLanes="c05_C2_0" intLanes=":nC06_0_0" shape="10405.00,101.60 10405.00,98.40 10405.00,101.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nC07" type="dead_end" x="10605.00" y="100.00" incLanes="c06_0" intLanes="" shape="10605.00,98.40 10605.00,101.60"/>
    <junction id="nD01" type="rail_signal" x="8500.00" y="-100.00" incLanes="d00_0" intLanes=":nD01_0_0" shape="8500.20,-98.40 8500.20,-101.60 8499.91,-101.60 8499.80,-101.59 8499.70,-101.57 8499.58,-101.54 8499.42,-101.50">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nD02" type="rail_signal" x="8895.00" y="-100.00" incLanes="d01_0" intLanes=":nD02_0_0" shape="8895.00,-98.40 8895.00,-101.60 8895.00,-98.40">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nD03" type="rail_signal" x="9255.00" y="-100.00" incLanes="d02_D1_0" intLanes=":nD03_0_0" shape="9255.00,-98.40 9255.00,-101.60 9255.00,-98.40">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nD04" type="rail_signal" x="9650.00" y="-100.00" incLanes="d03_0" intLanes=":nD04_0_0" shape="9650.00,-98.40 9650.00,-101.60 9650.00,-98.40">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nD05" type="rail_signal" x="10045.00" y="-100.00" incLanes="d04_0" intLanes=":nD05_0_0" shape="10045.00,-98.40 10045.00,-101.60 10045.00,-98.40">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nD06" type="rail_signal" x="10405.00" y="-100.00" incLanes="d05_D2_0" intLanes=":nD06_0_0" shape="10405.00,-98.40 10405.00,-101.60 10405.00,-98.40">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nD07" type="dead_end" x="10605.00" y="-100.00" incLanes="d06_0" intLanes="" shape="10605.00,-101.60 10605.00,-98.40"/>
    <junction id="nT01" type="rail_signal" x="3955.00" y="0.00" incLanes="t00_0" intLanes=":nT01_0_0" shape="3955.00,1.60 3955.00,-1.60 3955.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nT02" type="rail_signal" x="4315.00" y="0.00" incLanes="t01_T1_0" intLanes=":nT02_0_0" shape="4315.00,1.60 4315.00,-1.60 4315.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nT03" type="rail_signal" x="4700.00" y="0.00" incLanes="t02_0" intLanes=":nT03_0_0" shape="4700.00,1.60 4700.00,-1.60 4700.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nT04" type="rail_signal" x="5095.00" y="0.00" incLanes="t03_0" intLanes=":nT04_0_0" shape="5095.00,1.60 5095.00,-1.60 5095.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nT05" type="rail_signal" x="5455.00" y="0.00" incLanes="t04_T2_0" intLanes=":nT05_0_0" shape="5455.00,1.60 5455.00,-1.60 5455.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nT06" type="rail_signal" x="5855.00" y="0.00" incLanes="t05_0" intLanes=":nT06_0_0" shape="5855.00,1.60 5855.00,-1.60 5855.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nT07" type="rail_signal" x="6255.00" y="0.00" incLanes="t06_0" intLanes=":nT07_0_0" shape="6255.00,1.60 6255.00,-1.60 6255.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nT08" type="rail_signal" x="6615.00" y="0.00" incLanes="t07_T3_0" intLanes=":nT08_0_0" shape="6615.00,1.60 6615.00,-1.60 6615.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nT09" type="rail_signal" x="7000.00" y="0.00" incLanes="t08_0" intLanes=":nT09_0_0" shape="7000.00,1.60 7000.00,-1.60 7000.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nT10" type="rail_signal" x="7395.00" y="0.00" incLanes="t09_0" intLanes=":nT10_0_0" shape="7395.00,1.60 7395.00,-1.60 7395.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="nT11" type="rail_signal" x="7755.00" y="0.00" incLanes="t10_T4_0" intLanes=":nT11_0_0" shape="7755.00,1.60 7755.00,-1.60 7755.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <connection from="a00_A1" to="a01" fromLane="0" toLane="0" via=":nA01_0_0" tl="nA01" linkIndex="0" dir="s" state="O"/>
    <connection from="a01" to="a02" fromLane="0" toLane="0" via=":nA02_0_0" tl="nA02" linkIndex="0" dir="s" state="O"/>
    <connection from="a02" to="a03_A2" fromLane="0" toLane="0" via=":nA03_0_0" tl="nA03" linkIndex="0" dir="s" state="O"/>
    <connection from="a03_A2" to="a04" fromLane="0" toLane="0" via=":nA04_0_0" tl="nA04" linkIndex="0" dir="s" state="O"/>
    <connection from="a04" to="a05" fromLane="0" toLane="0" via=":nA05_0_0" tl="nA05" linkIndex="0" dir="s" state="O"/>
    <connection from="a05" to="a06_A3" fromLane="0" toLane="0" via=":nA06_0_0" tl="nA06" linkIndex="0" dir="s" state="O"/>
    <connection from="a06_A3" to="a07" fromLane="0" toLane="0" via=":nA07_0_0" tl="nA07" linkIndex="0" dir="s" state="O"/>
    <connection from="a07" to="a08" fromLane="0" toLane="0" via=":nA08_0_0" tl="nA08" linkIndex="0" dir="s" state="O"/>
    <connection from="a08" to="t00" fromLane="0" toLane="0" via=":J1_1_0" tl="J1" linkIndex="1" dir="s" state="o"/>
    <connection from="b00_B1" to="b01" fromLane="0" toLane="0" via=":nB01_0_0" tl="nB01" linkIndex="0" dir="s" state="O"/>
    <connection from="b01" to="b02" fromLane="0" toLane="0" via=":nB02_0_0" tl="nB02" linkIndex="0" dir="s" state="O"/>
    <connection from="b02" to="b03_B2" fromLane="0" toLane="0" via=":nB03_0_0" tl="nB03" linkIndex="0" dir="s" state="O"/>
    <connection from="b03_B2" to="b04" fromLane="0" toLane="0" via=":nB04_0_0" tl="nB04" linkIndex="0" dir="s" state="O"/>
    <connection from="b04" to="b05" fromLane="0" toLane="0" via=":nB05_0_0" tl="nB05" linkIndex="0" dir="s" state="O"/>
    <connection from="b05" to="t00" fromLane="0" toLane="0" via=":J1_0_0" tl="J1" linkIndex="0" dir="s" state="O"/>
    <connection from="c00" to="c01" fromLane="0" toLane="0" via=":nC01_0_0" tl="nC01" linkIndex="0" dir="s" state="O"/>
    <connection from="c01" to="c02_C1" fromLane="0" toLane="0" via=":nC02_0_0" tl="nC02" linkIndex="0" dir="s" state="O"/>
    <connection from="c02_C1" to="c03" fromLane="0" toLane="0" via=":nC03_0_0" tl="nC03" linkIndex="0" dir="s" state="O"/>
    <connection from="c03" to="c04" fromLane="0" toLane="0" via=":nC04_0_0" tl="nC04" linkIndex="0" dir="s" state="O"/>
    <connection from="c04" to="c05_C2" fromLane="0" toLane="0" via=":nC05_0_0" tl="nC05" linkIndex="0" dir="s" state="O"/>
    <connection from="c05_C2" to="c06" fromLane="0" toLane="0" via=":nC06_0_0" tl="nC06" linkIndex="0" dir="s" state="O"/>
    <connection from="d00" to="d01" fromLane="0" toLane="0" via=":nD01_0_0" tl="nD01" linkIndex="0" dir="s" state="O"/>
    <connection from="d01" to="d02_D1" fromLane="0" toLane="0" via=":nD02_0_0" tl="nD02" linkIndex="0" dir="s" state="O"/>
    <connection from="d02_D1" to="d03" fromLane="0" toLane="0" via=":nD03_0_0" tl="nD03" linkIndex="0" dir="s" state="O"/>
    <connection from="d03" to="d04" fromLane="0" toLane="0" via=":nD04_0_0" tl="nD04" linkIndex="0" dir="s" state="O"/>
    <connection from="d04" to="d05_D2" fromLane="0" toLane="0" via=":nD05_0_0" tl="nD05" linkIndex="0" dir="s" state="O"/>
    <connection from="d05_D2" to="d06" fromLane="0" toLane="0" via=":nD06_0_0" tl="nD06" linkIndex="0" dir="s" state="O"/>
    <connection from="t00" to="t01_T1" fromLane="0" toLane="0" via=":nT01_0_0" tl="nT01" linkIndex="0" dir="s" state="O"/>
    <connection from="t01_T1" to="t02" fromLane="0" toLane="0" via=":nT02_0_0" tl="nT02" linkIndex="0" dir="s" state="O"/>
    <connection from="t02" to="t03" fromLane="0" toLane="0" via=":nT03_0_0" tl="nT03" linkIndex="0" dir="s" state="O"/>
    <connection from="t03" to="t04_T2" fromLane="0" toLane="0" via=":nT04_0_0" tl="nT04" linkIndex="0" dir="s" state="O"/>
    <connection from="t04_T2" to="t05" fromLane="0" toLane="0" via=":nT05_0_0" tl="nT05" linkIndex="0" dir="s" state="O"/>
    <connection from="t05" to="t06" fromLane="0" toLane="0" via=":nT06_0_0" tl="nT06" linkIndex="0" dir="s" state="O"/>
    <connection from="t06" to="t07_T3" fromLane="0" toLane="0" via=":nT07_0_0" tl="nT07" linkIndex="0" dir="s" state="O"/>
    <connection from="t07_T3" to="t08" fromLane="0" toLane="0" via=":nT08_0_0" tl="nT08" linkIndex="0" dir="s" state="O"/>
    <connection from="t08" to="t09" fromLane="0" toLane="0" via=":nT09_0_0" tl="nT09" linkIndex="0" dir="s" state="O"/>
    <connection from="t09" to="t10_T4" fromLane="0" toLane="0" via=":nT10_0_0" tl="nT10" linkIndex="0" dir="s" state="O"/>
    <connection from="t10_T4" to="t11" fromLane="0" toLane="0" via=":nT11_0_0" tl="nT11" linkIndex="0" dir="s" state="O"/>
    <connection from="t11" to="d00" fromLane="0" toLane="0" via=":J2_0_0" tl="J2" linkIndex="0" dir="R" state="O"/>
    <connection from="t11" to="c00" fromLane="0" toLane="0" via=":J2_1_0" tl="J2" linkIndex="1" dir="s" state="O"/>

    <connection from=":J1_0" to="t00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J1_1" to="t00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J2_0" to="d00" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":J2_1" to="c00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nA01_0" to="a01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nA02_0" to="a02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nA03_0" to="a03_A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nA04_0" to="a04" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nA05_0" to="a05" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nA06_0" to="a06_A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nA07_0" to="a07" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nA08_0" to="a08" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nB01_0" to="b01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nB02_0" to="b02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nB03_0" to="b03_B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nB04_0" to="b04" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nB05_0" to="b05" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nC01_0" to="c01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nC02_0" to="c02_C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nC03_0" to="c03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nC04_0" to="c04" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nC05_0" to="c05_C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nC06_0" to="c06" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nD01_0" to="d01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nD02_0" to="d02_D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nD03_0" to="d03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nD04_0" to="d04" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nD05_0" to="d05_D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nD06_0" to="d06" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nT01_0" to="t01_T1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nT02_0" to="t02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nT03_0" to="t03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nT04_0" to="t04_T2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nT05_0" to="t05" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nT06_0" to="t06" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nT07_0" to="t07_T3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nT08_0" to="t08" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nT09_0" to="t09" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nT10_0" to="t10_T4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nT11_0" to="t11" fromLane="0" toLane="0" dir="s" state="M"/>

</net>

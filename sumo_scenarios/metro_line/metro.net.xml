<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-21T15:58:00.719712+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="metro.nod.xml"/>
        <edge-files value="metro.edg.xml"/>
        <connection-files value="metro.con.xml"/>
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
        <no-turnarounds value="false"/>
    </junctions>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-550.00,0.00,13800.00,20.00" origBoundary="-550.00,0.00,13800.00,20.00" projParameter="!"/>

    <edge id=":JE_0" function="internal">
        <lane id=":JE_0_0" index="0" allow="subway" speed="11.11" length="3.00" shape="13352.75,10.00 13351.86,9.98 13351.25,9.96 13350.64,9.96 13349.76,10.02"/>
    </edge>
    <edge id=":JE_1" function="internal">
        <lane id=":JE_1_0" index="0" allow="subway" speed="11.11" length="3.00" shape="13349.75,9.98 13350.64,10.04 13351.25,10.04 13351.86,10.02 13352.75,10.00"/>
    </edge>
    <edge id=":JW_0" function="internal">
        <lane id=":JW_0_0" index="0" allow="subway" speed="11.11" length="3.00" shape="-99.75,10.02 -100.64,9.96 -101.25,9.96 -101.86,9.98 -102.75,10.00"/>
    </edge>
    <edge id=":JW_1" function="internal">
        <lane id=":JW_1_0" index="0" allow="subway" speed="11.11" length="3.00" shape="-102.75,10.00 -101.86,10.02 -101.25,10.04 -100.64,10.04 -99.76,9.98"/>
    </edge>
    <edge id=":PE_0" function="internal">
        <lane id=":PE_0_0" index="0" allow="subway" speed="0.10" length="0.10" shape="13800.00,10.00 13800.00,10.00"/>
    </edge>
    <edge id=":PW_0" function="internal">
        <lane id=":PW_0_0" index="0" allow="subway" speed="0.10" length="0.10" shape="-550.00,10.00 -550.00,10.00"/>
    </edge>
    <edge id=":e0b_0" function="internal">
        <lane id=":e0b_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="940.00,0.00 940.00,0.00"/>
    </edge>
    <edge id=":e0s_0" function="internal">
        <lane id=":e0s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="440.00,0.00 440.00,0.00"/>
    </edge>
    <edge id=":e10b_0" function="internal">
        <lane id=":e10b_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="12150.00,0.00 12150.00,0.00"/>
    </edge>
    <edge id=":e10s_0" function="internal">
        <lane id=":e10s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="11600.00,0.00 11600.00,0.00"/>
    </edge>
    <edge id=":e11b_0" function="internal">
        <lane id=":e11b_0_0" index="0" allow="subway" speed="16.66" length="0.10" shape="13250.00,0.00 13250.00,0.00"/>
    </edge>
    <edge id=":e11s_0" function="internal">
        <lane id=":e11s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="12700.00,0.00 12700.00,0.00"/>
    </edge>
    <edge id=":e1b_0" function="internal">
        <lane id=":e1b_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="2040.00,0.00 2040.00,0.00"/>
    </edge>
    <edge id=":e1s_0" function="internal">
        <lane id=":e1s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="1440.00,0.00 1440.00,0.00"/>
    </edge>
    <edge id=":e2b_0" function="internal">
        <lane id=":e2b_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="2930.00,0.00 2930.00,0.00"/>
    </edge>
    <edge id=":e2s_0" function="internal">
        <lane id=":e2s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="2640.00,0.00 2640.00,0.00"/>
    </edge>
    <edge id=":e3b_0" function="internal">
        <lane id=":e3b_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="4000.00,0.00 4000.00,0.00"/>
    </edge>
    <edge id=":e3s_0" function="internal">
        <lane id=":e3s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="3300.00,0.00 3300.00,0.00"/>
    </edge>
    <edge id=":e4b_0" function="internal">
        <lane id=":e4b_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="5225.00,0.00 5225.00,0.00"/>
    </edge>
    <edge id=":e4s_0" function="internal">
        <lane id=":e4s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="4700.00,0.00 4700.00,0.00"/>
    </edge>
    <edge id=":e5b_0" function="internal">
        <lane id=":e5b_0_0" index="0" allow="subway" speed="16.67" length="0.10" shape="6550.00,0.00 6550.00,0.00"/>
    </edge>
    <edge id=":e5s_0" function="internal">
        <lane id=":e5s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="5750.00,0.00 5750.00,0.00"/>
    </edge>
    <edge id=":e6b_0" function="internal">
        <lane id=":e6b_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="7750.00,0.00 7750.00,0.00"/>
    </edge>
    <edge id=":e6s_0" function="internal">
        <lane id=":e6s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="7350.00,0.00 7350.00,0.00"/>
    </edge>
    <edge id=":e7b_0" function="internal">
        <lane id=":e7b_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="8800.00,0.00 8800.00,0.00"/>
    </edge>
    <edge id=":e7s_0" function="internal">
        <lane id=":e7s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="8150.00,0.00 8150.00,0.00"/>
    </edge>
    <edge id=":e8b_0" function="internal">
        <lane id=":e8b_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="9780.00,0.00 9780.00,0.00"/>
    </edge>
    <edge id=":e8s_0" function="internal">
        <lane id=":e8s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="9450.00,0.00 9450.00,0.00"/>
    </edge>
    <edge id=":e9b_0" function="internal">
        <lane id=":e9b_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="10875.00,0.00 10875.00,0.00"/>
    </edge>
    <edge id=":e9s_0" function="internal">
        <lane id=":e9s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="10150.00,0.00 10150.00,0.00"/>
    </edge>
    <edge id=":eh_0" function="internal">
        <lane id=":eh_0_0" index="0" allow="subway" speed="16.66" length="0.10" shape="0.00,0.00 0.00,0.00"/>
    </edge>
    <edge id=":ez0a_0" function="internal">
        <lane id=":ez0a_0_0" index="0" allow="subway" speed="19.45" length="0.10" shape="6178.00,0.00 6178.00,0.00"/>
    </edge>
    <edge id=":ez0b_0" function="internal">
        <lane id=":ez0b_0_0" index="0" allow="subway" speed="19.45" length="0.10" shape="6678.00,0.00 6678.00,0.00"/>
    </edge>
    <edge id=":w0b_0" function="internal">
        <lane id=":w0b_0_0" index="0" allow="subway" speed="16.66" length="0.10" shape="0.00,20.00 0.00,20.00"/>
    </edge>
    <edge id=":w0s_0" function="internal">
        <lane id=":w0s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="80.00,20.00 80.00,20.00"/>
    </edge>
    <edge id=":w10b_0" function="internal">
        <lane id=":w10b_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="10515.00,20.00 10515.00,20.00"/>
    </edge>
    <edge id=":w10s_0" function="internal">
        <lane id=":w10s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="11240.00,20.00 11240.00,20.00"/>
    </edge>
    <edge id=":w11b_0" function="internal">
        <lane id=":w11b_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="11790.00,20.00 11790.00,20.00"/>
    </edge>
    <edge id=":w11s_0" function="internal">
        <lane id=":w11s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="12340.00,20.00 12340.00,20.00"/>
    </edge>
    <edge id=":w1b_0" function="internal">
        <lane id=":w1b_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="580.00,20.00 580.00,20.00"/>
    </edge>
    <edge id=":w1s_0" function="internal">
        <lane id=":w1s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="1080.00,20.00 1080.00,20.00"/>
    </edge>
    <edge id=":w2b_0" function="internal">
        <lane id=":w2b_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="1680.00,20.00 1680.00,20.00"/>
    </edge>
    <edge id=":w2s_0" function="internal">
        <lane id=":w2s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="2280.00,20.00 2280.00,20.00"/>
    </edge>
    <edge id=":w3b_0" function="internal">
        <lane id=":w3b_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="2650.00,20.00 2650.00,20.00"/>
    </edge>
    <edge id=":w3s_0" function="internal">
        <lane id=":w3s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="2940.00,20.00 2940.00,20.00"/>
    </edge>
    <edge id=":w4b_0" function="internal">
        <lane id=":w4b_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="3640.00,20.00 3640.00,20.00"/>
    </edge>
    <edge id=":w4s_0" function="internal">
        <lane id=":w4s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="4340.00,20.00 4340.00,20.00"/>
    </edge>
    <edge id=":w5b_0" function="internal">
        <lane id=":w5b_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="4865.00,20.00 4865.00,20.00"/>
    </edge>
    <edge id=":w5s_0" function="internal">
        <lane id=":w5s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="5390.00,20.00 5390.00,20.00"/>
    </edge>
    <edge id=":w6b_0" function="internal">
        <lane id=":w6b_0_0" index="0" allow="subway" speed="16.67" length="0.10" shape="6190.00,20.00 6190.00,20.00"/>
    </edge>
    <edge id=":w6s_0" function="internal">
        <lane id=":w6s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="6990.00,20.00 6990.00,20.00"/>
    </edge>
    <edge id=":w7b_0" function="internal">
        <lane id=":w7b_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="7390.00,20.00 7390.00,20.00"/>
    </edge>
    <edge id=":w7s_0" function="internal">
        <lane id=":w7s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="7790.00,20.00 7790.00,20.00"/>
    </edge>
    <edge id=":w8b_0" function="internal">
        <lane id=":w8b_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="8440.00,20.00 8440.00,20.00"/>
    </edge>
    <edge id=":w8s_0" function="internal">
        <lane id=":w8s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="9090.00,20.00 9090.00,20.00"/>
    </edge>
    <edge id=":w9b_0" function="internal">
        <lane id=":w9b_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="9460.00,20.00 9460.00,20.00"/>
    </edge>
    <edge id=":w9s_0" function="internal">
        <lane id=":w9s_0_0" index="0" allow="subway" speed="22.22" length="0.10" shape="9790.00,20.00 9790.00,20.00"/>
    </edge>
    <edge id=":wh_0" function="internal">
        <lane id=":wh_0_0" index="0" allow="subway" speed="16.66" length="0.10" shape="13250.00,20.00 13250.00,20.00"/>
    </edge>
    <edge id=":wz0a_0" function="internal">
        <lane id=":wz0a_0_0" index="0" allow="subway" speed="19.45" length="0.10" shape="6178.00,20.00 6178.00,20.00"/>
    </edge>
    <edge id=":wz0b_0" function="internal">
        <lane id=":wz0b_0_0" index="0" allow="subway" speed="19.45" length="0.10" shape="6678.00,20.00 6678.00,20.00"/>
    </edge>

    <edge id="-pE" from="PE" to="JE" priority="-1" spreadType="center" bidi="pE">
        <lane id="-pE_0" index="0" allow="subway" speed="11.11" length="447.25" shape="13800.00,10.00 13352.75,10.00"/>
    </edge>
    <edge id="-pW" from="PW" to="JW" priority="-1" spreadType="center" bidi="pW">
        <lane id="-pW_0" index="0" allow="subway" speed="11.11" length="447.25" shape="-550.00,10.00 -102.75,10.00"/>
    </edge>
    <edge id="e00" from="JW" to="eh" priority="-1" spreadType="center">
        <lane id="e00_0" index="0" allow="subway" speed="11.11" length="100.25" shape="-99.76,9.98 0.00,0.00"/>
    </edge>
    <edge id="e01" from="eh" to="e0s" priority="-1" spreadType="center">
        <lane id="e01_0" index="0" allow="subway" speed="22.22" length="440.00" shape="0.00,0.00 440.00,0.00"/>
    </edge>
    <edge id="e02" from="e0s" to="e0b" priority="-1" spreadType="center">
        <lane id="e02_0" index="0" allow="subway" speed="22.22" length="500.00" shape="440.00,0.00 940.00,0.00"/>
    </edge>
    <edge id="e03" from="e0b" to="e1s" priority="-1" spreadType="center">
        <lane id="e03_0" index="0" allow="subway" speed="22.22" length="500.00" shape="940.00,0.00 1440.00,0.00"/>
    </edge>
    <edge id="e04" from="e1s" to="e1b" priority="-1" spreadType="center">
        <lane id="e04_0" index="0" allow="subway" speed="22.22" length="600.00" shape="1440.00,0.00 2040.00,0.00"/>
    </edge>
    <edge id="e05" from="e1b" to="e2s" priority="-1" spreadType="center">
        <lane id="e05_0" index="0" allow="subway" speed="22.22" length="600.00" shape="2040.00,0.00 2640.00,0.00"/>
    </edge>
    <edge id="e06" from="e2s" to="e2b" priority="-1" spreadType="center">
        <lane id="e06_0" index="0" allow="subway" speed="22.22" length="290.00" shape="2640.00,0.00 2930.00,0.00"/>
    </edge>
    <edge id="e07" from="e2b" to="e3s" priority="-1" spreadType="center">
        <lane id="e07_0" index="0" allow="subway" speed="22.22" length="370.00" shape="2930.00,0.00 3300.00,0.00"/>
    </edge>
    <edge id="e08" from="e3s" to="e3b" priority="-1" spreadType="center">
        <lane id="e08_0" index="0" allow="subway" speed="22.22" length="700.00" shape="3300.00,0.00 4000.00,0.00"/>
    </edge>
    <edge id="e09" from="e3b" to="e4s" priority="-1" spreadType="center">
        <lane id="e09_0" index="0" allow="subway" speed="22.22" length="700.00" shape="4000.00,0.00 4700.00,0.00"/>
    </edge>
    <edge id="e10" from="e4s" to="e4b" priority="-1" spreadType="center">
        <lane id="e10_0" index="0" allow="subway" speed="22.22" length="525.00" shape="4700.00,0.00 5225.00,0.00"/>
    </edge>
    <edge id="e11" from="e4b" to="e5s" priority="-1" spreadType="center">
        <lane id="e11_0" index="0" allow="subway" speed="22.22" length="525.00" shape="5225.00,0.00 5750.00,0.00"/>
    </edge>
    <edge id="e12" from="e5s" to="ez0a" priority="-1" spreadType="center">
        <lane id="e12_0" index="0" allow="subway" speed="22.22" length="428.00" shape="5750.00,0.00 6178.00,0.00"/>
    </edge>
    <edge id="e13" from="ez0a" to="e5b" priority="-1" spreadType="center">
        <lane id="e13_0" index="0" allow="subway" speed="16.67" length="372.00" shape="6178.00,0.00 6550.00,0.00"/>
    </edge>
    <edge id="e14" from="e5b" to="ez0b" priority="-1" spreadType="center">
        <lane id="e14_0" index="0" allow="subway" speed="16.67" length="128.00" shape="6550.00,0.00 6678.00,0.00"/>
    </edge>
    <edge id="e15" from="ez0b" to="e6s" priority="-1" spreadType="center">
        <lane id="e15_0" index="0" allow="subway" speed="22.22" length="672.00" shape="6678.00,0.00 7350.00,0.00"/>
    </edge>
    <edge id="e16" from="e6s" to="e6b" priority="-1" spreadType="center">
        <lane id="e16_0" index="0" allow="subway" speed="22.22" length="400.00" shape="7350.00,0.00 7750.00,0.00"/>
    </edge>
    <edge id="e17" from="e6b" to="e7s" priority="-1" spreadType="center">
        <lane id="e17_0" index="0" allow="subway" speed="22.22" length="400.00" shape="7750.00,0.00 8150.00,0.00"/>
    </edge>
    <edge id="e18" from="e7s" to="e7b" priority="-1" spreadType="center">
        <lane id="e18_0" index="0" allow="subway" speed="22.22" length="650.00" shape="8150.00,0.00 8800.00,0.00"/>
    </edge>
    <edge id="e19" from="e7b" to="e8s" priority="-1" spreadType="center">
        <lane id="e19_0" index="0" allow="subway" speed="22.22" length="650.00" shape="8800.00,0.00 9450.00,0.00"/>
    </edge>
    <edge id="e20" from="e8s" to="e8b" priority="-1" spreadType="center">
        <lane id="e20_0" index="0" allow="subway" speed="22.22" length="330.00" shape="9450.00,0.00 9780.00,0.00"/>
    </edge>
    <edge id="e21" from="e8b" to="e9s" priority="-1" spreadType="center">
        <lane id="e21_0" index="0" allow="subway" speed="22.22" length="370.00" shape="9780.00,0.00 10150.00,0.00"/>
    </edge>
    <edge id="e22" from="e9s" to="e9b" priority="-1" spreadType="center">
        <lane id="e22_0" index="0" allow="subway" speed="22.22" length="725.00" shape="10150.00,0.00 10875.00,0.00"/>
    </edge>
    <edge id="e23" from="e9b" to="e10s" priority="-1" spreadType="center">
        <lane id="e23_0" index="0" allow="subway" speed="22.22" length="725.00" shape="10875.00,0.00 11600.00,0.00"/>
    </edge>
    <edge id="e24" from="e10s" to="e10b" priority="-1" spreadType="center">
        <lane id="e24_0" index="0" allow="subway" speed="22.22" length="550.00" shape="11600.00,0.00 12150.00,0.00"/>
    </edge>
    <edge id="e25" from="e10b" to="e11s" priority="-1" spreadType="center">
        <lane id="e25_0" index="0" allow="subway" speed="22.22" length="550.00" shape="12150.00,0.00 12700.00,0.00"/>
    </edge>
    <edge id="e26" from="e11s" to="e11b" priority="-1" spreadType="center">
        <lane id="e26_0" index="0" allow="subway" speed="22.22" length="550.00" shape="12700.00,0.00 13250.00,0.00"/>
    </edge>
    <edge id="e27" from="e11b" to="JE" priority="-1" spreadType="center">
        <lane id="e27_0" index="0" allow="subway" speed="11.11" length="100.25" shape="13250.00,0.00 13349.75,9.98"/>
    </edge>
    <edge id="pE" from="JE" to="PE" priority="-1" spreadType="center" bidi="-pE">
        <lane id="pE_0" index="0" allow="subway" speed="11.11" length="447.25" shape="13352.75,10.00 13800.00,10.00"/>
    </edge>
    <edge id="pW" from="JW" to="PW" priority="-1" spreadType="center" bidi="-pW">
        <lane id="pW_0" index="0" allow="subway" speed="11.11" length="447.25" shape="-102.75,10.00 -550.00,10.00"/>
    </edge>
    <edge id="w00" from="JE" to="wh" priority="-1" spreadType="center">
        <lane id="w00_0" index="0" allow="subway" speed="11.11" length="100.25" shape="13349.76,10.02 13250.00,20.00"/>
    </edge>
    <edge id="w01" from="wh" to="w11s" priority="-1" spreadType="center">
        <lane id="w01_0" index="0" allow="subway" speed="22.22" length="910.00" shape="13250.00,20.00 12340.00,20.00"/>
    </edge>
    <edge id="w02" from="w11s" to="w11b" priority="-1" spreadType="center">
        <lane id="w02_0" index="0" allow="subway" speed="22.22" length="550.00" shape="12340.00,20.00 11790.00,20.00"/>
    </edge>
    <edge id="w03" from="w11b" to="w10s" priority="-1" spreadType="center">
        <lane id="w03_0" index="0" allow="subway" speed="22.22" length="550.00" shape="11790.00,20.00 11240.00,20.00"/>
    </edge>
    <edge id="w04" from="w10s" to="w10b" priority="-1" spreadType="center">
        <lane id="w04_0" index="0" allow="subway" speed="22.22" length="725.00" shape="11240.00,20.00 10515.00,20.00"/>
    </edge>
    <edge id="w05" from="w10b" to="w9s" priority="-1" spreadType="center">
        <lane id="w05_0" index="0" allow="subway" speed="22.22" length="725.00" shape="10515.00,20.00 9790.00,20.00"/>
    </edge>
    <edge id="w06" from="w9s" to="w9b" priority="-1" spreadType="center">
        <lane id="w06_0" index="0" allow="subway" speed="22.22" length="330.00" shape="9790.00,20.00 9460.00,20.00"/>
    </edge>
    <edge id="w07" from="w9b" to="w8s" priority="-1" spreadType="center">
        <lane id="w07_0" index="0" allow="subway" speed="22.22" length="370.00" shape="9460.00,20.00 9090.00,20.00"/>
    </edge>
    <edge id="w08" from="w8s" to="w8b" priority="-1" spreadType="center">
        <lane id="w08_0" index="0" allow="subway" speed="22.22" length="650.00" shape="9090.00,20.00 8440.00,20.00"/>
    </edge>
    <edge id="w09" from="w8b" to="w7s" priority="-1" spreadType="center">
        <lane id="w09_0" index="0" allow="subway" speed="22.22" length="650.00" shape="8440.00,20.00 7790.00,20.00"/>
    </edge>
    <edge id="w10" from="w7s" to="w7b" priority="-1" spreadType="center">
        <lane id="w10_0" index="0" allow="subway" speed="22.22" length="400.00" shape="7790.00,20.00 7390.00,20.00"/>
    </edge>
    <edge id="w11" from="w7b" to="w6s" priority="-1" spreadType="center">
        <lane id="w11_0" index="0" allow="subway" speed="22.22" length="400.00" shape="7390.00,20.00 6990.00,20.00"/>
    </edge>
    <edge id="w12" from="w6s" to="wz0b" priority="-1" spreadType="center">
        <lane id="w12_0" index="0" allow="subway" speed="22.22" length="312.00" shape="6990.00,20.00 6678.00,20.00"/>
    </edge>
    <edge id="w13" from="wz0b" to="w6b" priority="-1" spreadType="center">
        <lane id="w13_0" index="0" allow="subway" speed="16.67" length="488.00" shape="6678.00,20.00 6190.00,20.00"/>
    </edge>
    <edge id="w14" from="w6b" to="wz0a" priority="-1" spreadType="center">
        <lane id="w14_0" index="0" allow="subway" speed="16.67" length="12.00" shape="6190.00,20.00 6178.00,20.00"/>
    </edge>
    <edge id="w15" from="wz0a" to="w5s" priority="-1" spreadType="center">
        <lane id="w15_0" index="0" allow="subway" speed="22.22" length="788.00" shape="6178.00,20.00 5390.00,20.00"/>
    </edge>
    <edge id="w16" from="w5s" to="w5b" priority="-1" spreadType="center">
        <lane id="w16_0" index="0" allow="subway" speed="22.22" length="525.00" shape="5390.00,20.00 4865.00,20.00"/>
    </edge>
    <edge id="w17" from="w5b" to="w4s" priority="-1" spreadType="center">
        <lane id="w17_0" index="0" allow="subway" speed="22.22" length="525.00" shape="4865.00,20.00 4340.00,20.00"/>
    </edge>
    <edge id="w18" from="w4s" to="w4b" priority="-1" spreadType="center">
        <lane id="w18_0" index="0" allow="subway" speed="22.22" length="700.00" shape="4340.00,20.00 3640.00,20.00"/>
    </edge>
    <edge id="w19" from="w4b" to="w3s" priority="-1" spreadType="center">
        <lane id="w19_0" index="0" allow="subway" speed="22.22" length="700.00" shape="3640.00,20.00 2940.00,20.00"/>
    </edge>
    <edge id="w20" from="w3s" to="w3b" priority="-1" spreadType="center">
        <lane id="w20_0" index="0" allow="subway" speed="22.22" length="290.00" shape="2940.00,20.00 2650.00,20.00"/>
    </edge>
    <edge id="w21" from="w3b" to="w2s" priority="-1" spreadType="center">
        <lane id="w21_0" index="0" allow="subway" speed="22.22" length="370.00" shape="2650.00,20.00 2280.00,20.00"/>
    </edge>
    <edge id="w22" from="w2s" to="w2b" priority="-1" spreadType="center">
        <lane id="w22_0" index="0" allow="subway" speed="22.22" length="600.00" shape="2280.00,20.00 1680.00,20.00"/>
    </edge>
    <edge id="w23" from="w2b" to="w1s" priority="-1" spreadType="center">
        <lane id="w23_0" index="0" allow="subway" speed="22.22" length="600.00" shape="1680.00,20.00 1080.00,20.00"/>
    </edge>
    <edge id="w24" from="w1s" to="w1b" priority="-1" spreadType="center">
        <lane id="w24_0" index="0" allow="subway" speed="22.22" length="500.00" shape="1080.00,20.00 580.00,20.00"/>
    </edge>
    <edge id="w25" from="w1b" to="w0s" priority="-1" spreadType="center">
        <lane id="w25_0" index="0" allow="subway" speed="22.22" length="500.00" shape="580.00,20.00 80.00,20.00"/>
    </edge>
    <edge id="w26" from="w0s" to="w0b" priority="-1" spreadType="center">
        <lane id="w26_0" index="0" allow="subway" speed="22.22" length="80.00" shape="80.00,20.00 0.00,20.00"/>
    </edge>
    <edge id="w27" from="w0b" to="JW" priority="-1" spreadType="center">
        <lane id="w27_0" index="0" allow="subway" speed="11.11" length="100.25" shape="0.00,20.00 -99.75,10.02"/>
    </edge>

    <junction id="JE" type="rail_signal" x="13350.00" y="10.00" incLanes="-pE_0 e27_0" intLanes=":JE_0_0 :JE_1_0" shape="13352.75,11.60 13352.75,8.40 13351.58,8.42 13351.17,8.43 13350.76,8.43 13350.26,8.41 13349.59,8.35 13349.91,11.62 13350.96,11.55 13351.33,11.56 13351.70,11.57 13352.15,11.59">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="JW" type="rail_signal" x="-100.00" y="10.00" incLanes="w27_0 -pW_0" intLanes=":JW_0_0 :JW_1_0" shape="-99.59,11.65 -99.91,8.38 -100.96,8.45 -101.33,8.44 -101.70,8.43 -102.15,8.41 -102.75,8.40 -102.75,11.60 -101.58,11.58 -101.17,11.57 -100.76,11.57 -100.26,11.59">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="PE" type="priority" x="13800.00" y="10.00" incLanes="pE_0" intLanes=":PE_0_0" shape="13800.00,8.40 13800.00,11.60 13800.00,8.40 13800.00,11.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="PW" type="priority" x="-550.00" y="10.00" incLanes="pW_0" intLanes=":PW_0_0" shape="-550.00,11.60 -550.00,8.40 -550.00,11.60 -550.00,8.40">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e0b" type="rail_signal" x="940.00" y="0.00" incLanes="e02_0" intLanes=":e0b_0_0" shape="940.00,1.60 940.00,-1.60 940.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e0s" type="rail_signal" x="440.00" y="0.00" incLanes="e01_0" intLanes=":e0s_0_0" shape="440.00,1.60 440.00,-1.60 440.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e10b" type="rail_signal" x="12150.00" y="0.00" incLanes="e24_0" intLanes=":e10b_0_0" shape="12150.00,1.60 12150.00,-1.60 12150.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e10s" type="rail_signal" x="11600.00" y="0.00" incLanes="e23_0" intLanes=":e10s_0_0" shape="11600.00,1.60 11600.00,-1.60 11600.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e11b" type="rail_signal" x="13250.00" y="0.00" incLanes="e26_0" intLanes=":e11b_0_0" shape="13249.92,1.60 13250.24,-1.58 13250.08,-1.60 13249.99,-1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e11s" type="rail_signal" x="12700.00" y="0.00" incLanes="e25_0" intLanes=":e11s_0_0" shape="12700.00,1.60 12700.00,-1.60 12700.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e1b" type="rail_signal" x="2040.00" y="0.00" incLanes="e04_0" intLanes=":e1b_0_0" shape="2040.00,1.60 2040.00,-1.60 2040.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e1s" type="rail_signal" x="1440.00" y="0.00" incLanes="e03_0" intLanes=":e1s_0_0" shape="1440.00,1.60 1440.00,-1.60 1440.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e2b" type="rail_signal" x="2930.00" y="0.00" incLanes="e06_0" intLanes=":e2b_0_0" shape="2930.00,1.60 2930.00,-1.60 2930.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e2s" type="rail_signal" x="2640.00" y="0.00" incLanes="e05_0" intLanes=":e2s_0_0" shape="2640.00,1.60 2640.00,-1.60 2640.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e3b" type="rail_signal" x="4000.00" y="0.00" incLanes="e08_0" intLanes=":e3b_0_0" shape="4000.00,1.60 4000.00,-1.60 4000.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e3s" type="rail_signal" x="3300.00" y="0.00" incLanes="e07_0" intLanes=":e3s_0_0" shape="3300.00,1.60 3300.00,-1.60 3300.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e4b" type="rail_signal" x="5225.00" y="0.00" incLanes="e10_0" intLanes=":e4b_0_0" shape="5225.00,1.60 5225.00,-1.60 5225.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e4s" type="rail_signal" x="4700.00" y="0.00" incLanes="e09_0" intLanes=":e4s_0_0" shape="4700.00,1.60 4700.00,-1.60 4700.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e5b" type="rail_signal" x="6550.00" y="0.00" incLanes="e13_0" intLanes=":e5b_0_0" shape="6550.00,1.60 6550.00,-1.60 6550.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e5s" type="rail_signal" x="5750.00" y="0.00" incLanes="e11_0" intLanes=":e5s_0_0" shape="5750.00,1.60 5750.00,-1.60 5750.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e6b" type="rail_signal" x="7750.00" y="0.00" incLanes="e16_0" intLanes=":e6b_0_0" shape="7750.00,1.60 7750.00,-1.60 7750.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e6s" type="rail_signal" x="7350.00" y="0.00" incLanes="e15_0" intLanes=":e6s_0_0" shape="7350.00,1.60 7350.00,-1.60 7350.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e7b" type="rail_signal" x="8800.00" y="0.00" incLanes="e18_0" intLanes=":e7b_0_0" shape="8800.00,1.60 8800.00,-1.60 8800.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e7s" type="rail_signal" x="8150.00" y="0.00" incLanes="e17_0" intLanes=":e7s_0_0" shape="8150.00,1.60 8150.00,-1.60 8150.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e8b" type="rail_signal" x="9780.00" y="0.00" incLanes="e20_0" intLanes=":e8b_0_0" shape="9780.00,1.60 9780.00,-1.60 9780.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e8s" type="rail_signal" x="9450.00" y="0.00" incLanes="e19_0" intLanes=":e8s_0_0" shape="9450.00,1.60 9450.00,-1.60 9450.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e9b" type="rail_signal" x="10875.00" y="0.00" incLanes="e22_0" intLanes=":e9b_0_0" shape="10875.00,1.60 10875.00,-1.60 10875.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="e9s" type="rail_signal" x="10150.00" y="0.00" incLanes="e21_0" intLanes=":e9s_0_0" shape="10150.00,1.60 10150.00,-1.60 10150.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="eh" type="rail_signal" x="0.00" y="0.00" incLanes="e00_0" intLanes=":eh_0_0" shape="0.08,1.60 0.08,-1.60 -0.08,-1.60 -0.17,-1.59">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="ez0a" type="priority" x="6178.00" y="0.00" incLanes="e12_0" intLanes=":ez0a_0_0" shape="6178.00,1.60 6178.00,-1.60 6178.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="ez0b" type="priority" x="6678.00" y="0.00" incLanes="e14_0" intLanes=":ez0b_0_0" shape="6678.00,1.60 6678.00,-1.60 6678.00,1.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w0b" type="rail_signal" x="0.00" y="20.00" incLanes="w26_0" intLanes=":w0b_0_0" shape="0.08,21.60 0.08,18.40 -0.24,21.58 -0.08,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w0s" type="rail_signal" x="80.00" y="20.00" incLanes="w25_0" intLanes=":w0s_0_0" shape="80.00,21.60 80.00,18.40 80.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w10b" type="rail_signal" x="10515.00" y="20.00" incLanes="w04_0" intLanes=":w10b_0_0" shape="10515.00,21.60 10515.00,18.40 10515.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w10s" type="rail_signal" x="11240.00" y="20.00" incLanes="w03_0" intLanes=":w10s_0_0" shape="11240.00,21.60 11240.00,18.40 11240.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w11b" type="rail_signal" x="11790.00" y="20.00" incLanes="w02_0" intLanes=":w11b_0_0" shape="11790.00,21.60 11790.00,18.40 11790.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w11s" type="rail_signal" x="12340.00" y="20.00" incLanes="w01_0" intLanes=":w11s_0_0" shape="12340.00,21.60 12340.00,18.40 12340.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w1b" type="rail_signal" x="580.00" y="20.00" incLanes="w24_0" intLanes=":w1b_0_0" shape="580.00,21.60 580.00,18.40 580.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w1s" type="rail_signal" x="1080.00" y="20.00" incLanes="w23_0" intLanes=":w1s_0_0" shape="1080.00,21.60 1080.00,18.40 1080.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w2b" type="rail_signal" x="1680.00" y="20.00" incLanes="w22_0" intLanes=":w2b_0_0" shape="1680.00,21.60 1680.00,18.40 1680.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w2s" type="rail_signal" x="2280.00" y="20.00" incLanes="w21_0" intLanes=":w2s_0_0" shape="2280.00,21.60 2280.00,18.40 2280.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w3b" type="rail_signal" x="2650.00" y="20.00" incLanes="w20_0" intLanes=":w3b_0_0" shape="2650.00,21.60 2650.00,18.40 2650.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w3s" type="rail_signal" x="2940.00" y="20.00" incLanes="w19_0" intLanes=":w3s_0_0" shape="2940.00,21.60 2940.00,18.40 2940.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w4b" type="rail_signal" x="3640.00" y="20.00" incLanes="w18_0" intLanes=":w4b_0_0" shape="3640.00,21.60 3640.00,18.40 3640.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w4s" type="rail_signal" x="4340.00" y="20.00" incLanes="w17_0" intLanes=":w4s_0_0" shape="4340.00,21.60 4340.00,18.40 4340.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w5b" type="rail_signal" x="4865.00" y="20.00" incLanes="w16_0" intLanes=":w5b_0_0" shape="4865.00,21.60 4865.00,18.40 4865.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w5s" type="rail_signal" x="5390.00" y="20.00" incLanes="w15_0" intLanes=":w5s_0_0" shape="5390.00,21.60 5390.00,18.40 5390.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w6b" type="rail_signal" x="6190.00" y="20.00" incLanes="w13_0" intLanes=":w6b_0_0" shape="6190.00,21.60 6190.00,18.40 6190.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w6s" type="rail_signal" x="6990.00" y="20.00" incLanes="w11_0" intLanes=":w6s_0_0" shape="6990.00,21.60 6990.00,18.40 6990.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w7b" type="rail_signal" x="7390.00" y="20.00" incLanes="w10_0" intLanes=":w7b_0_0" shape="7390.00,21.60 7390.00,18.40 7390.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w7s" type="rail_signal" x="7790.00" y="20.00" incLanes="w09_0" intLanes=":w7s_0_0" shape="7790.00,21.60 7790.00,18.40 7790.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w8b" type="rail_signal" x="8440.00" y="20.00" incLanes="w08_0" intLanes=":w8b_0_0" shape="8440.00,21.60 8440.00,18.40 8440.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w8s" type="rail_signal" x="9090.00" y="20.00" incLanes="w07_0" intLanes=":w8s_0_0" shape="9090.00,21.60 9090.00,18.40 9090.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w9b" type="rail_signal" x="9460.00" y="20.00" incLanes="w06_0" intLanes=":w9b_0_0" shape="9460.00,21.60 9460.00,18.40 9460.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="w9s" type="rail_signal" x="9790.00" y="20.00" incLanes="w05_0" intLanes=":w9s_0_0" shape="9790.00,21.60 9790.00,18.40 9790.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="wh" type="rail_signal" x="13250.00" y="20.00" incLanes="w00_0" intLanes=":wh_0_0" shape="13250.24,21.58 13249.92,18.40 13249.92,21.60 13250.08,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="wz0a" type="priority" x="6178.00" y="20.00" incLanes="w14_0" intLanes=":wz0a_0_0" shape="6178.00,21.60 6178.00,18.40 6178.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="wz0b" type="priority" x="6678.00" y="20.00" incLanes="w12_0" intLanes=":wz0b_0_0" shape="6678.00,21.60 6678.00,18.40 6678.00,21.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <connection from="-pE" to="w00" fromLane="0" toLane="0" via=":JE_0_0" tl="JE" linkIndex="0" dir="s" state="O"/>
    <connection from="-pW" to="e00" fromLane="0" toLane="0" via=":JW_1_0" tl="JW" linkIndex="1" dir="s" state="O"/>
    <connection from="e00" to="e01" fromLane="0" toLane="0" via=":eh_0_0" tl="eh" linkIndex="0" dir="s" state="O"/>
    <connection from="e01" to="e02" fromLane="0" toLane="0" via=":e0s_0_0" tl="e0s" linkIndex="0" dir="s" state="O"/>
    <connection from="e02" to="e03" fromLane="0" toLane="0" via=":e0b_0_0" tl="e0b" linkIndex="0" dir="s" state="O"/>
    <connection from="e03" to="e04" fromLane="0" toLane="0" via=":e1s_0_0" tl="e1s" linkIndex="0" dir="s" state="O"/>
    <connection from="e04" to="e05" fromLane="0" toLane="0" via=":e1b_0_0" tl="e1b" linkIndex="0" dir="s" state="O"/>
    <connection from="e05" to="e06" fromLane="0" toLane="0" via=":e2s_0_0" tl="e2s" linkIndex="0" dir="s" state="O"/>
    <connection from="e06" to="e07" fromLane="0" toLane="0" via=":e2b_0_0" tl="e2b" linkIndex="0" dir="s" state="O"/>
    <connection from="e07" to="e08" fromLane="0" toLane="0" via=":e3s_0_0" tl="e3s" linkIndex="0" dir="s" state="O"/>
    <connection from="e08" to="e09" fromLane="0" toLane="0" via=":e3b_0_0" tl="e3b" linkIndex="0" dir="s" state="O"/>
    <connection from="e09" to="e10" fromLane="0" toLane="0" via=":e4s_0_0" tl="e4s" linkIndex="0" dir="s" state="O"/>
    <connection from="e10" to="e11" fromLane="0" toLane="0" via=":e4b_0_0" tl="e4b" linkIndex="0" dir="s" state="O"/>
    <connection from="e11" to="e12" fromLane="0" toLane="0" via=":e5s_0_0" tl="e5s" linkIndex="0" dir="s" state="O"/>
    <connection from="e12" to="e13" fromLane="0" toLane="0" via=":ez0a_0_0" dir="s" state="M"/>
    <connection from="e13" to="e14" fromLane="0" toLane="0" via=":e5b_0_0" tl="e5b" linkIndex="0" dir="s" state="O"/>
    <connection from="e14" to="e15" fromLane="0" toLane="0" via=":ez0b_0_0" dir="s" state="M"/>
    <connection from="e15" to="e16" fromLane="0" toLane="0" via=":e6s_0_0" tl="e6s" linkIndex="0" dir="s" state="O"/>
    <connection from="e16" to="e17" fromLane="0" toLane="0" via=":e6b_0_0" tl="e6b" linkIndex="0" dir="s" state="O"/>
    <connection from="e17" to="e18" fromLane="0" toLane="0" via=":e7s_0_0" tl="e7s" linkIndex="0" dir="s" state="O"/>
    <connection from="e18" to="e19" fromLane="0" toLane="0" via=":e7b_0_0" tl="e7b" linkIndex="0" dir="s" state="O"/>
    <connection from="e19" to="e20" fromLane="0" toLane="0" via=":e8s_0_0" tl="e8s" linkIndex="0" dir="s" state="O"/>
    <connection from="e20" to="e21" fromLane="0" toLane="0" via=":e8b_0_0" tl="e8b" linkIndex="0" dir="s" state="O"/>
    <connection from="e21" to="e22" fromLane="0" toLane="0" via=":e9s_0_0" tl="e9s" linkIndex="0" dir="s" state="O"/>
    <connection from="e22" to="e23" fromLane="0" toLane="0" via=":e9b_0_0" tl="e9b" linkIndex="0" dir="s" state="O"/>
    <connection from="e23" to="e24" fromLane="0" toLane="0" via=":e10s_0_0" tl="e10s" linkIndex="0" dir="s" state="O"/>
    <connection from="e24" to="e25" fromLane="0" toLane="0" via=":e10b_0_0" tl="e10b" linkIndex="0" dir="s" state="O"/>
    <connection from="e25" to="e26" fromLane="0" toLane="0" via=":e11s_0_0" tl="e11s" linkIndex="0" dir="s" state="O"/>
    <connection from="e26" to="e27" fromLane="0" toLane="0" via=":e11b_0_0" tl="e11b" linkIndex="0" dir="s" state="O"/>
    <connection from="e27" to="pE" fromLane="0" toLane="0" via=":JE_1_0" tl="JE" linkIndex="1" dir="s" state="O"/>
    <connection from="pE" to="-pE" fromLane="0" toLane="0" speed="0.10" via=":PE_0_0" dir="t" state="M"/>
    <connection from="pW" to="-pW" fromLane="0" toLane="0" speed="0.10" via=":PW_0_0" dir="t" state="M"/>
    <connection from="w00" to="w01" fromLane="0" toLane="0" via=":wh_0_0" tl="wh" linkIndex="0" dir="s" state="O"/>
    <connection from="w01" to="w02" fromLane="0" toLane="0" via=":w11s_0_0" tl="w11s" linkIndex="0" dir="s" state="O"/>
    <connection from="w02" to="w03" fromLane="0" toLane="0" via=":w11b_0_0" tl="w11b" linkIndex="0" dir="s" state="O"/>
    <connection from="w03" to="w04" fromLane="0" toLane="0" via=":w10s_0_0" tl="w10s" linkIndex="0" dir="s" state="O"/>
    <connection from="w04" to="w05" fromLane="0" toLane="0" via=":w10b_0_0" tl="w10b" linkIndex="0" dir="s" state="O"/>
    <connection from="w05" to="w06" fromLane="0" toLane="0" via=":w9s_0_0" tl="w9s" linkIndex="0" dir="s" state="O"/>
    <connection from="w06" to="w07" fromLane="0" toLane="0" via=":w9b_0_0" tl="w9b" linkIndex="0" dir="s" state="O"/>
    <connection from="w07" to="w08" fromLane="0" toLane="0" via=":w8s_0_0" tl="w8s" linkIndex="0" dir="s" state="O"/>
    <connection from="w08" to="w09" fromLane="0" toLane="0" via=":w8b_0_0" tl="w8b" linkIndex="0" dir="s" state="O"/>
    <connection from="w09" to="w10" fromLane="0" toLane="0" via=":w7s_0_0" tl="w7s" linkIndex="0" dir="s" state="O"/>
    <connection from="w10" to="w11" fromLane="0" toLane="0" via=":w7b_0_0" tl="w7b" linkIndex="0" dir="s" state="O"/>
    <connection from="w11" to="w12" fromLane="0" toLane="0" via=":w6s_0_0" tl="w6s" linkIndex="0" dir="s" state="O"/>
    <connection from="w12" to="w13" fromLane="0" toLane="0" via=":wz0b_0_0" dir="s" state="M"/>
    <connection from="w13" to="w14" fromLane="0" toLane="0" via=":w6b_0_0" tl="w6b" linkIndex="0" dir="s" state="O"/>
    <connection from="w14" to="w15" fromLane="0" toLane="0" via=":wz0a_0_0" dir="s" state="M"/>
    <connection from="w15" to="w16" fromLane="0" toLane="0" via=":w5s_0_0" tl="w5s" linkIndex="0" dir="s" state="O"/>
    <connection from="w16" to="w17" fromLane="0" toLane="0" via=":w5b_0_0" tl="w5b" linkIndex="0" dir="s" state="O"/>
    <connection from="w17" to="w18" fromLane="0" toLane="0" via=":w4s_0_0" tl="w4s" linkIndex="0" dir="s" state="O"/>
    <connection from="w18" to="w19" fromLane="0" toLane="0" via=":w4b_0_0" tl="w4b" linkIndex="0" dir="s" state="O"/>
    <connection from="w19" to="w20" fromLane="0" toLane="0" via=":w3s_0_0" tl="w3s" linkIndex="0" dir="s" state="O"/>
    <connection from="w20" to="w21" fromLane="0" toLane="0" via=":w3b_0_0" tl="w3b" linkIndex="0" dir="s" state="O"/>
    <connection from="w21" to="w22" fromLane="0" toLane="0" via=":w2s_0_0" tl="w2s" linkIndex="0" dir="s" state="O"/>
    <connection from="w22" to="w23" fromLane="0" toLane="0" via=":w2b_0_0" tl="w2b" linkIndex="0" dir="s" state="O"/>
    <connection from="w23" to="w24" fromLane="0" toLane="0" via=":w1s_0_0" tl="w1s" linkIndex="0" dir="s" state="O"/>
    <connection from="w24" to="w25" fromLane="0" toLane="0" via=":w1b_0_0" tl="w1b" linkIndex="0" dir="s" state="O"/>
    <connection from="w25" to="w26" fromLane="0" toLane="0" via=":w0s_0_0" tl="w0s" linkIndex="0" dir="s" state="O"/>
    <connection from="w26" to="w27" fromLane="0" toLane="0" via=":w0b_0_0" tl="w0b" linkIndex="0" dir="s" state="O"/>
    <connection from="w27" to="pW" fromLane="0" toLane="0" via=":JW_0_0" tl="JW" linkIndex="0" dir="s" state="O"/>

    <connection from=":JE_0" to="w00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":JE_1" to="pE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":JW_0" to="pW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":JW_1" to="e00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":PE_0" to="-pE" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":PW_0" to="-pW" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":e0b_0" to="e03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e0s_0" to="e02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e10b_0" to="e25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e10s_0" to="e24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e11b_0" to="e27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e11s_0" to="e26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1b_0" to="e05" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1s_0" to="e04" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e2b_0" to="e07" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e2s_0" to="e06" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e3b_0" to="e09" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e3s_0" to="e08" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e4b_0" to="e11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e4s_0" to="e10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e5b_0" to="e14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e5s_0" to="e12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e6b_0" to="e17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e6s_0" to="e16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e7b_0" to="e19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e7s_0" to="e18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e8b_0" to="e21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e8s_0" to="e20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e9b_0" to="e23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e9s_0" to="e22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eh_0" to="e01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ez0a_0" to="e13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ez0b_0" to="e15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w0b_0" to="w27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w0s_0" to="w26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w10b_0" to="w05" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w10s_0" to="w04" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w11b_0" to="w03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w11s_0" to="w02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1b_0" to="w25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1s_0" to="w24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w2b_0" to="w23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w2s_0" to="w22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w3b_0" to="w21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w3s_0" to="w20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w4b_0" to="w19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w4s_0" to="w18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w5b_0" to="w17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w5s_0" to="w16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w6b_0" to="w14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w6s_0" to="w12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w7b_0" to="w11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w7s_0" to="w10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w8b_0" to="w09" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w8s_0" to="w08" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w9b_0" to="w07" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w9s_0" to="w06" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wh_0" to="w01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wz0a_0" to="w15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wz0b_0" to="w13" fromLane="0" toLane="0" dir="s" state="M"/>

</net>

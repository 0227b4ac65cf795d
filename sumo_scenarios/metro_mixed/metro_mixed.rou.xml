<?xml version="1.0" encoding="UTF-8"?>
<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <!-- metro_mixed: metro_line_one_way's timetable with 4-car (80 m, 255 t) and 6-car (120 m, 575 t)
         trains in every convoy: 4-car leader, 6-car behind it, 4-car behind that.
         Rail model, custom train; Table I per-mass physics: maxTraction = 2 N/kg * M,
         resCoef_* = Davis C0/C1/C2 * M / 1000 (kN), massFactor 1. decel = the train's service
         braking SB, emergencyDecel = its emergency braking EB (see the project README). -->
    <vType id="metro4" vClass="subway" length="80" minGap="10" maxSpeed="22.22" accel="2.0" decel="1.3" emergencyDecel="1.7" sigma="0" carFollowModel="Rail" trainType="custom" mass="255000" massFactor="1" maxTraction="510" maxPower="11424" resCoef_constant="2.9988" resCoef_linear="0.197921" resCoef_quadratic="0.00408"/>
    <vType id="metro6" vClass="subway" length="120" minGap="10" maxSpeed="22.22" accel="2.0" decel="1.1" emergencyDecel="1.5" sigma="0" carFollowModel="Rail" trainType="custom" mass="575000" massFactor="1" maxTraction="1150" maxPower="25760" resCoef_constant="6.762" resCoef_linear="0.446292" resCoef_quadratic="0.0092"/>
    <route id="line" edges="e00_S01 e01 e02 e03_S02 e04 e05 e06_S03 e07 e08_S04 e09 e10 e11 e12_S05 e13 e14 e15_S06 e16 e17 e18 e19 e20_S07 e21 e22_S08 e23 e24 e25_S09 e26 e27_S10 e28 e29 e30 e31_S11 e32 e33 e34 e35_S12 e36"/>
    <vehicle id="c00.0" type="metro4" route="line" depart="0" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c00.1" type="metro6" route="line" depart="0" departPos="350" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c00.2" type="metro4" route="line" depart="0" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c01.0" type="metro4" route="line" depart="300" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c01.1" type="metro6" route="line" depart="300" departPos="350" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c01.2" type="metro4" route="line" depart="300" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c02.0" type="metro4" route="line" depart="600" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c02.1" type="metro6" route="line" depart="600" departPos="350" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c02.2" type="metro4" route="line" depart="600" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c03.0" type="metro4" route="line" depart="900" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c03.1" type="metro6" route="line" depart="900" departPos="350" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c03.2" type="metro4" route="line" depart="900" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c04.0" type="metro4" route="line" depart="1200" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c04.1" type="metro6" route="line" depart="1200" departPos="350" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c04.2" type="metro4" route="line" depart="1200" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c05.0" type="metro4" route="line" depart="1500" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c05.1" type="metro6" route="line" depart="1500" departPos="350" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c05.2" type="metro4" route="line" depart="1500" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c06.0" type="metro4" route="line" depart="1800" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c06.1" type="metro6" route="line" depart="1800" departPos="350" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c06.2" type="metro4" route="line" depart="1800" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c07.0" type="metro4" route="line" depart="2100" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c07.1" type="metro6" route="line" depart="2100" departPos="350" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c07.2" type="metro4" route="line" depart="2100" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c08.0" type="metro4" route="line" depart="2400" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c08.1" type="metro6" route="line" depart="2400" departPos="350" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c08.2" type="metro4" route="line" depart="2400" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c09.0" type="metro4" route="line" depart="2700" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c09.1" type="metro6" route="line" depart="2700" departPos="350" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c09.2" type="metro4" route="line" depart="2700" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c10.0" type="metro4" route="line" depart="3000" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c10.1" type="metro6" route="line" depart="3000" departPos="350" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c10.2" type="metro4" route="line" depart="3000" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c11.0" type="metro4" route="line" depart="3300" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c11.1" type="metro6" route="line" depart="3300" departPos="350" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
    <vehicle id="c11.2" type="metro4" route="line" depart="3300" departPos="220" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="S01" duration="30"/>
        <stop busStop="S02" duration="25"/>
        <stop busStop="S03" duration="35"/>
        <stop busStop="S04" duration="28"/>
        <stop busStop="S05" duration="40"/>
        <stop busStop="S06" duration="32"/>
        <stop busStop="S07" duration="27"/>
        <stop busStop="S08" duration="38"/>
        <stop busStop="S09" duration="25"/>
        <stop busStop="S10" duration="33"/>
        <stop busStop="S11" duration="30"/>
        <stop busStop="S12" duration="40"/>
    </vehicle>
</routes>

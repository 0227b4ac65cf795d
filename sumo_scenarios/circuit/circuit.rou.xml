<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="metro" vClass="subway" length="100" minGap="10" maxSpeed="22.22" accel="2.0" decel="1.5" emergencyDecel="1.8" sigma="0" carFollowModel="Rail" trainType="custom" mass="383000" massFactor="1" maxTraction="766.0" maxPower="17100" resCoef_constant="4.50408" resCoef_linear="0.29726928" resCoef_quadratic="0.006128"/> <!-- rerouted at lp_rr -->
    <vType id="metro_vc" vClass="subway" length="100" minGap="10" maxSpeed="22.22" accel="2.0" decel="1.5" emergencyDecel="1.8" sigma="0" carFollowModel="Rail" trainType="custom" mass="383000" massFactor="1" maxTraction="766.0" maxPower="17100" resCoef_constant="4.50408" resCoef_linear="0.29726928" resCoef_quadratic="0.006128"/> <!-- convoy trains: same physics, not rerouted -->
    <route id="E1_1lap" edges="en1_0_E1 en1_1 en1_2 lp01 lp02 lp03_L1 lp04 lp05 lp06 lp07_L2 lp08 lp09 lp10 lp11 lp12_L3 lp13 lp14 lp15_L4 lp16 lp17 lp18 lp19 lp20_L5 lp_rr lp00 lp01 lp02 lp03_L1 lp04 lp05 lp06 lp07_L2 lp08 lp09 lp10 lp11 lp12_L3 lp13 lp14 lp15_L4 lp16 lp17 lp18 lp19 lp20_L5 lp_rr ex_0 ex_1"/>
    <vehicle id="E1_00" type="metro_vc" route="E1_1lap" depart="0" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E1" duration="30"/>
        <stop busStop="L1" duration="30"/>
        <stop busStop="L2" duration="25"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
        <stop busStop="L1" duration="30"/>
        <stop busStop="L2" duration="25"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E1_01" type="metro_vc" route="E1_1lap" depart="0" departPos="330" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="E1" duration="30"/>
        <stop busStop="L1" duration="30"/>
        <stop busStop="L2" duration="25"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
        <stop busStop="L1" duration="30"/>
        <stop busStop="L2" duration="25"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <route id="E2_0lap" edges="en2_0_E2 en2_1 en2_2 lp10 lp11 lp12_L3 lp13 lp14 lp15_L4 lp16 lp17 lp18 lp19 lp20_L5 lp_rr ex_0 ex_1"/>
    <vehicle id="E2_02" type="metro" route="E2_0lap" depart="60" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E2" duration="30"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <route id="E3_0lap" edges="en3_0_E3 en3_1 en3_2 lp18 lp19 lp20_L5 lp_rr ex_0 ex_1"/>
    <vehicle id="E3_03" type="metro" route="E3_0lap" depart="120" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E3" duration="30"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <route id="E1_0lap" edges="en1_0_E1 en1_1 en1_2 lp01 lp02 lp03_L1 lp04 lp05 lp06 lp07_L2 lp08 lp09 lp10 lp11 lp12_L3 lp13 lp14 lp15_L4 lp16 lp17 lp18 lp19 lp20_L5 lp_rr ex_0 ex_1"/>
    <vehicle id="E1_04" type="metro" route="E1_0lap" depart="180" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E1" duration="30"/>
        <stop busStop="L1" duration="30"/>
        <stop busStop="L2" duration="25"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E2_05" type="metro" route="E2_0lap" depart="240" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E2" duration="30"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E3_06" type="metro" route="E3_0lap" depart="300" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E3" duration="30"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E1_07" type="metro" route="E1_0lap" depart="360" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E1" duration="30"/>
        <stop busStop="L1" duration="30"/>
        <stop busStop="L2" duration="25"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E2_08" type="metro" route="E2_0lap" depart="420" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E2" duration="30"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E3_09" type="metro" route="E3_0lap" depart="480" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E3" duration="30"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E1_10" type="metro" route="E1_0lap" depart="540" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E1" duration="30"/>
        <stop busStop="L1" duration="30"/>
        <stop busStop="L2" duration="25"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E2_11" type="metro" route="E2_0lap" depart="600" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E2" duration="30"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E3_12" type="metro" route="E3_0lap" depart="660" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E3" duration="30"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E1_13" type="metro_vc" route="E1_1lap" depart="720" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E1" duration="30"/>
        <stop busStop="L1" duration="30"/>
        <stop busStop="L2" duration="25"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
        <stop busStop="L1" duration="30"/>
        <stop busStop="L2" duration="25"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E1_14" type="metro_vc" route="E1_1lap" depart="720" departPos="330" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="E1" duration="30"/>
        <stop busStop="L1" duration="30"/>
        <stop busStop="L2" duration="25"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
        <stop busStop="L1" duration="30"/>
        <stop busStop="L2" duration="25"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E2_15" type="metro" route="E2_0lap" depart="780" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E2" duration="30"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E3_16" type="metro" route="E3_0lap" depart="840" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E3" duration="30"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E1_17" type="metro" route="E1_0lap" depart="900" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E1" duration="30"/>
        <stop busStop="L1" duration="30"/>
        <stop busStop="L2" duration="25"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E2_18" type="metro" route="E2_0lap" depart="960" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E2" duration="30"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E3_19" type="metro" route="E3_0lap" depart="1020" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E3" duration="30"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E1_20" type="metro" route="E1_0lap" depart="1080" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E1" duration="30"/>
        <stop busStop="L1" duration="30"/>
        <stop busStop="L2" duration="25"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E2_21" type="metro" route="E2_0lap" depart="1140" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E2" duration="30"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E3_22" type="metro" route="E3_0lap" depart="1200" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E3" duration="30"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E1_23" type="metro" route="E1_0lap" depart="1260" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E1" duration="30"/>
        <stop busStop="L1" duration="30"/>
        <stop busStop="L2" duration="25"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E2_24" type="metro" route="E2_0lap" depart="1320" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E2" duration="30"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E3_25" type="metro" route="E3_0lap" depart="1380" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E3" duration="30"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E1_26" type="metro_vc" route="E1_1lap" depart="1440" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E1" duration="30"/>
        <stop busStop="L1" duration="30"/>
        <stop busStop="L2" duration="25"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
        <stop busStop="L1" duration="30"/>
        <stop busStop="L2" duration="25"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E1_27" type="metro_vc" route="E1_1lap" depart="1440" departPos="330" departSpeed="0" arrivalPos="max" insertionChecks="none">
        <stop busStop="E1" duration="30"/>
        <stop busStop="L1" duration="30"/>
        <stop busStop="L2" duration="25"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
        <stop busStop="L1" duration="30"/>
        <stop busStop="L2" duration="25"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E2_28" type="metro" route="E2_0lap" depart="1500" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E2" duration="30"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
    <vehicle id="E3_29" type="metro" route="E3_0lap" depart="1560" departPos="440" departSpeed="0" arrivalPos="max">
        <stop busStop="E3" duration="30"/>
        <stop busStop="L5" duration="32"/>
    </vehicle>
</routes>

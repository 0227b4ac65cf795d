<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <trainStop id="L1" name="North Gate" lane="lp03_L1_0" startPos="5" endPos="345"/> <!-- loop s 405..745 m -->
    <trainStop id="L2" name="Observatory" lane="lp07_L2_0" startPos="5" endPos="345"/> <!-- loop s 1255..1595 m -->
    <trainStop id="L3" name="West Market" lane="lp12_L3_0" startPos="5" endPos="345"/> <!-- loop s 2155..2495 m -->
    <trainStop id="L4" name="Old Mill" lane="lp15_L4_0" startPos="5" endPos="345"/> <!-- loop s 2905..3245 m -->
    <trainStop id="L5" name="South Quay" lane="lp20_L5_0" startPos="5" endPos="345"/> <!-- loop s 3755..4095 m -->
    <trainStop id="E1" name="Depot East" lane="en1_0_E1_0" startPos="100" endPos="440"/>
    <trainStop id="E2" name="Depot West" lane="en2_0_E2_0" startPos="100" endPos="440"/>
    <trainStop id="E3" name="Depot South" lane="en3_0_E3_0" startPos="100" endPos="440"/>
    <route id="lap_exit" edges="lp_rr ex_0 ex_1"/>
    <route id="lap_more" edges="lp_rr lp00 lp01 lp02 lp03_L1 lp04 lp05 lp06 lp07_L2 lp08 lp09 lp10 lp11 lp12_L3 lp13 lp14 lp15_L4 lp16 lp17 lp18 lp19 lp20_L5 lp_rr ex_0 ex_1">
        <stop busStop="L1" duration="30"/>
        <stop busStop="L2" duration="25"/>
        <stop busStop="L3" duration="35"/>
        <stop busStop="L4" duration="28"/>
        <stop busStop="L5" duration="32"/>
    </route>
    <rerouter id="rr_exit" edges="lp_rr" vTypes="metro">
        <interval begin="0" end="1e9">
            <routeProbReroute id="lap_exit" probability="0.7"/>
            <routeProbReroute id="lap_more" probability="0.30000000000000004"/>
        </interval>
    </rerouter>
</additional>

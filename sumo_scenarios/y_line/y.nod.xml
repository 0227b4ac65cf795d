<?xml version="1.0" encoding="UTF-8"?>
<!-- y_line: branches A, B merge at J1; trunk; split at J2 into C, D. x = chainage in m (tools/make_y_line.py). -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="nA00" x="0" y="100" type="dead_end"/> <!-- start of branch A -->
    <node id="nA01" x="455" y="100" type="rail_signal"/> <!-- exit A1 -->
    <node id="nA02" x="800" y="100" type="rail_signal"/> <!-- block A1-A2 -->
    <node id="nA03" x="1095" y="100" type="rail_signal"/> <!-- home A2 -->
    <node id="nB00" x="1200" y="-100" type="dead_end"/> <!-- start of branch B -->
    <node id="nA04" x="1455" y="100" type="rail_signal"/> <!-- exit A2 -->
    <node id="nB01" x="1655" y="-100" type="rail_signal"/> <!-- exit B1 -->
    <node id="nA05" x="1875" y="100" type="rail_signal"/> <!-- block A2-A3 -->
    <node id="nB02" x="2000" y="-100" type="rail_signal"/> <!-- block B1-B2 -->
    <node id="nA06" x="2295" y="100" type="rail_signal"/> <!-- home A3 -->
    <node id="nB03" x="2295" y="-100" type="rail_signal"/> <!-- home B2 -->
    <node id="nA07" x="2655" y="100" type="rail_signal"/> <!-- exit A3 -->
    <node id="nB04" x="2655" y="-100" type="rail_signal"/> <!-- exit B2 -->
    <node id="nA08" x="3100" y="100" type="rail_signal"/> <!-- approach J1 (turnout starts) -->
    <node id="nB05" x="3100" y="-100" type="rail_signal"/> <!-- approach J1 (turnout starts) -->
    <node id="J1" x="3600" y="0" type="rail_signal"/> <!-- junction J1 -->
    <node id="nT01" x="3955" y="0" type="rail_signal"/> <!-- home T1 -->
    <node id="nT02" x="4315" y="0" type="rail_signal"/> <!-- exit T1 -->
    <node id="nT03" x="4700" y="0" type="rail_signal"/> <!-- block T1-T2 -->
    <node id="nT04" x="5095" y="0" type="rail_signal"/> <!-- home T2 -->
    <node id="nT05" x="5455" y="0" type="rail_signal"/> <!-- exit T2 -->
    <node id="nT06" x="5855" y="0" type="rail_signal"/> <!-- block T2-T3 -->
    <node id="nT07" x="6255" y="0" type="rail_signal"/> <!-- home T3 -->
    <node id="nT08" x="6615" y="0" type="rail_signal"/> <!-- exit T3 -->
    <node id="nT09" x="7000" y="0" type="rail_signal"/> <!-- block T3-T4 -->
    <node id="nT10" x="7395" y="0" type="rail_signal"/> <!-- home T4 -->
    <node id="nT11" x="7755" y="0" type="rail_signal"/> <!-- exit T4 -->
    <node id="J2" x="8100" y="0" type="rail_signal"/> <!-- junction J2 -->
    <node id="nC01" x="8500" y="100" type="rail_signal"/> <!-- turnout J2-C end -->
    <node id="nD01" x="8500" y="-100" type="rail_signal"/> <!-- turnout J2-D end -->
    <node id="nC02" x="8895" y="100" type="rail_signal"/> <!-- home C1 -->
    <node id="nD02" x="8895" y="-100" type="rail_signal"/> <!-- home D1 -->
    <node id="nC03" x="9255" y="100" type="rail_signal"/> <!-- exit C1 -->
    <node id="nD03" x="9255" y="-100" type="rail_signal"/> <!-- exit D1 -->
    <node id="nC04" x="9650" y="100" type="rail_signal"/> <!-- block C1-C2 -->
    <node id="nD04" x="9650" y="-100" type="rail_signal"/> <!-- block D1-D2 -->
    <node id="nC05" x="10045" y="100" type="rail_signal"/> <!-- home C2 -->
    <node id="nD05" x="10045" y="-100" type="rail_signal"/> <!-- home D2 -->
    <node id="nC06" x="10405" y="100" type="rail_signal"/> <!-- exit C2 -->
    <node id="nD06" x="10405" y="-100" type="rail_signal"/> <!-- exit D2 -->
    <node id="nC07" x="10605" y="100" type="dead_end"/> <!-- run-out, network end -->
    <node id="nD07" x="10605" y="-100" type="dead_end"/> <!-- run-out, network end -->
</nodes>

<?xml version="1.0" encoding="UTF-8"?>
<!-- One-direction single-track metro line, x coordinate = chainage in m. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="n00" x="0" y="0" type="dead_end"/> <!-- start -->
    <node id="n01" x="455" y="0" type="rail_signal"/> <!-- exit S01 -->
    <node id="n02" x="775" y="0" type="rail_signal"/> <!-- block S01-S02 1 -->
    <node id="n03" x="1095" y="0" type="rail_signal"/> <!-- home S02 -->
    <node id="n04" x="1455" y="0" type="rail_signal"/> <!-- exit S02 -->
    <node id="n05" x="1875" y="0" type="rail_signal"/> <!-- block S02-S03 1 -->
    <node id="n06" x="2295" y="0" type="rail_signal"/> <!-- home S03 -->
    <node id="n07" x="2655" y="0" type="rail_signal"/> <!-- exit S03 -->
    <node id="n08" x="2955" y="0" type="rail_signal"/> <!-- home S04 -->
    <node id="n09" x="3315" y="0" type="rail_signal"/> <!-- exit S04 -->
    <node id="n10" x="3662" y="0" type="rail_signal"/> <!-- block S04-S05 1 -->
    <node id="n11" x="4008" y="0" type="rail_signal"/> <!-- block S04-S05 2 -->
    <node id="n12" x="4355" y="0" type="rail_signal"/> <!-- home S05 -->
    <node id="n13" x="4715" y="0" type="rail_signal"/> <!-- exit S05 -->
    <node id="n14" x="5060" y="0" type="rail_signal"/> <!-- block S05-S06 1 -->
    <node id="n15" x="5405" y="0" type="rail_signal"/> <!-- home S06 -->
    <node id="n16" x="5765" y="0" type="rail_signal"/> <!-- exit S06 -->
    <node id="n17" x="6178" y="0" type="rail_signal"/> <!-- block S06-S07 1 -->
    <node id="n18" x="6592" y="0" type="rail_signal"/> <!-- block S06-S07 2 -->
    <node id="n19" x="6678" y="0" type="priority"/> <!-- curve end -->
    <node id="n20" x="7005" y="0" type="rail_signal"/> <!-- home S07 -->
    <node id="n21" x="7365" y="0" type="rail_signal"/> <!-- exit S07 -->
    <node id="n22" x="7805" y="0" type="rail_signal"/> <!-- home S08 -->
    <node id="n23" x="8165" y="0" type="rail_signal"/> <!-- exit S08 -->
    <node id="n24" x="8635" y="0" type="rail_signal"/> <!-- block S08-S09 1 -->
    <node id="n25" x="9105" y="0" type="rail_signal"/> <!-- home S09 -->
    <node id="n26" x="9465" y="0" type="rail_signal"/> <!-- exit S09 -->
    <node id="n27" x="9805" y="0" type="rail_signal"/> <!-- home S10 -->
    <node id="n28" x="10165" y="0" type="rail_signal"/> <!-- exit S10 -->
    <node id="n29" x="10528" y="0" type="rail_signal"/> <!-- block S10-S11 1 -->
    <node id="n30" x="10892" y="0" type="rail_signal"/> <!-- block S10-S11 2 -->
    <node id="n31" x="11255" y="0" type="rail_signal"/> <!-- home S11 -->
    <node id="n32" x="11615" y="0" type="rail_signal"/> <!-- exit S11 -->
    <node id="n33" x="11985" y="0" type="rail_signal"/> <!-- block S11-S12 1 -->
    <node id="n34" x="12300" y="0" type="priority"/> <!-- terminal approach start -->
    <node id="n35" x="12355" y="0" type="rail_signal"/> <!-- home S12 -->
    <node id="n36" x="12715" y="0" type="rail_signal"/> <!-- exit S12 -->
    <node id="n37" x="12915" y="0" type="dead_end"/> <!-- end -->
</nodes>

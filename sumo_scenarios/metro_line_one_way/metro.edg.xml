<?xml version="1.0" encoding="UTF-8"?>
<!-- Single track, vClass subway only. Edge ids ending in _Sxx contain the platform of station Sxx. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="e00_S01" from="n00" to="n01" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 0..455 m, 80 km/h -->
    <edge id="e01" from="n01" to="n02" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 455..775 m, 80 km/h -->
    <edge id="e02" from="n02" to="n03" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 775..1095 m, 80 km/h -->
    <edge id="e03_S02" from="n03" to="n04" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 1095..1455 m, 80 km/h -->
    <edge id="e04" from="n04" to="n05" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 1455..1875 m, 80 km/h -->
    <edge id="e05" from="n05" to="n06" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 1875..2295 m, 80 km/h -->
    <edge id="e06_S03" from="n06" to="n07" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 2295..2655 m, 80 km/h -->
    <edge id="e07" from="n07" to="n08" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 2655..2955 m, 80 km/h -->
    <edge id="e08_S04" from="n08" to="n09" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 2955..3315 m, 80 km/h -->
    <edge id="e09" from="n09" to="n10" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 3315..3662 m, 80 km/h -->
    <edge id="e10" from="n10" to="n11" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 3662..4008 m, 80 km/h -->
    <edge id="e11" from="n11" to="n12" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 4008..4355 m, 80 km/h -->
    <edge id="e12_S05" from="n12" to="n13" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 4355..4715 m, 80 km/h -->
    <edge id="e13" from="n13" to="n14" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 4715..5060 m, 80 km/h -->
    <edge id="e14" from="n14" to="n15" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 5060..5405 m, 80 km/h -->
    <edge id="e15_S06" from="n15" to="n16" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 5405..5765 m, 80 km/h -->
    <edge id="e16" from="n16" to="n17" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 5765..6178 m, 80 km/h -->
    <edge id="e17" from="n17" to="n18" numLanes="1" speed="16.67" allow="subway" spreadType="center"/> <!-- 6178..6592 m, 60 km/h -->
    <edge id="e18" from="n18" to="n19" numLanes="1" speed="16.67" allow="subway" spreadType="center"/> <!-- 6592..6678 m, 60 km/h -->
    <edge id="e19" from="n19" to="n20" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 6678..7005 m, 80 km/h -->
    <edge id="e20_S07" from="n20" to="n21" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 7005..7365 m, 80 km/h -->
    <edge id="e21" from="n21" to="n22" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 7365..7805 m, 80 km/h -->
    <edge id="e22_S08" from="n22" to="n23" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 7805..8165 m, 80 km/h -->
    <edge id="e23" from="n23" to="n24" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 8165..8635 m, 80 km/h -->
    <edge id="e24" from="n24" to="n25" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 8635..9105 m, 80 km/h -->
    <edge id="e25_S09" from="n25" to="n26" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 9105..9465 m, 80 km/h -->
    <edge id="e26" from="n26" to="n27" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 9465..9805 m, 80 km/h -->
    <edge id="e27_S10" from="n27" to="n28" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 9805..10165 m, 80 km/h -->
    <edge id="e28" from="n28" to="n29" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 10165..10528 m, 80 km/h -->
    <edge id="e29" from="n29" to="n30" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 10528..10892 m, 80 km/h -->
    <edge id="e30" from="n30" to="n31" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 10892..11255 m, 80 km/h -->
    <edge id="e31_S11" from="n31" to="n32" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 11255..11615 m, 80 km/h -->
    <edge id="e32" from="n32" to="n33" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 11615..11985 m, 80 km/h -->
    <edge id="e33" from="n33" to="n34" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 11985..12300 m, 80 km/h -->
    <edge id="e34" from="n34" to="n35" numLanes="1" speed="11.11" allow="subway" spreadType="center"/> <!-- 12300..12355 m, 40 km/h -->
    <edge id="e35_S12" from="n35" to="n36" numLanes="1" speed="11.11" allow="subway" spreadType="center"/> <!-- 12355..12715 m, 40 km/h -->
    <edge id="e36" from="n36" to="n37" numLanes="1" speed="11.11" allow="subway" spreadType="center"/> <!-- 12715..12915 m, 40 km/h -->
</edges>

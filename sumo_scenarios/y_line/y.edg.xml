<?xml version="1.0" encoding="UTF-8"?>
<!-- Single track, vClass subway only. Edge ids ending in _Xn contain the platform of station Xn; a08/b05/c00/d00 are the turnouts (length = x extent). -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="a00_A1" from="nA00" to="nA01" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 0..455 m, 80 km/h -->
    <edge id="a01" from="nA01" to="nA02" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 455..800 m, 80 km/h -->
    <edge id="a02" from="nA02" to="nA03" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 800..1095 m, 80 km/h -->
    <edge id="a03_A2" from="nA03" to="nA04" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 1095..1455 m, 80 km/h -->
    <edge id="a04" from="nA04" to="nA05" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 1455..1875 m, 80 km/h -->
    <edge id="a05" from="nA05" to="nA06" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 1875..2295 m, 80 km/h -->
    <edge id="a06_A3" from="nA06" to="nA07" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 2295..2655 m, 80 km/h -->
    <edge id="a07" from="nA07" to="nA08" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 2655..3100 m, 80 km/h -->
    <edge id="a08" from="nA08" to="J1" numLanes="1" speed="16.67" length="500" allow="subway" spreadType="center"/> <!-- 3100..3600 m, 60 km/h -->
    <edge id="b00_B1" from="nB00" to="nB01" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 1200..1655 m, 80 km/h -->
    <edge id="b01" from="nB01" to="nB02" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 1655..2000 m, 80 km/h -->
    <edge id="b02" from="nB02" to="nB03" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 2000..2295 m, 80 km/h -->
    <edge id="b03_B2" from="nB03" to="nB04" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 2295..2655 m, 80 km/h -->
    <edge id="b04" from="nB04" to="nB05" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 2655..3100 m, 80 km/h -->
    <edge id="b05" from="nB05" to="J1" numLanes="1" speed="16.67" length="500" allow="subway" spreadType="center"/> <!-- 3100..3600 m, 60 km/h -->
    <edge id="t00" from="J1" to="nT01" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 3600..3955 m, 80 km/h -->
    <edge id="t01_T1" from="nT01" to="nT02" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 3955..4315 m, 80 km/h -->
    <edge id="t02" from="nT02" to="nT03" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 4315..4700 m, 80 km/h -->
    <edge id="t03" from="nT03" to="nT04" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 4700..5095 m, 80 km/h -->
    <edge id="t04_T2" from="nT04" to="nT05" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 5095..5455 m, 80 km/h -->
    <edge id="t05" from="nT05" to="nT06" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 5455..5855 m, 80 km/h -->
    <edge id="t06" from="nT06" to="nT07" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 5855..6255 m, 80 km/h -->
    <edge id="t07_T3" from="nT07" to="nT08" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 6255..6615 m, 80 km/h -->
    <edge id="t08" from="nT08" to="nT09" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 6615..7000 m, 80 km/h -->
    <edge id="t09" from="nT09" to="nT10" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 7000..7395 m, 80 km/h -->
    <edge id="t10_T4" from="nT10" to="nT11" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 7395..7755 m, 80 km/h -->
    <edge id="t11" from="nT11" to="J2" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 7755..8100 m, 80 km/h -->
    <edge id="c00" from="J2" to="nC01" numLanes="1" speed="16.67" length="400" allow="subway" spreadType="center"/> <!-- 8100..8500 m, 60 km/h -->
    <edge id="c01" from="nC01" to="nC02" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 8500..8895 m, 80 km/h -->
    <edge id="c02_C1" from="nC02" to="nC03" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 8895..9255 m, 80 km/h -->
    <edge id="c03" from="nC03" to="nC04" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 9255..9650 m, 80 km/h -->
    <edge id="c04" from="nC04" to="nC05" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 9650..10045 m, 80 km/h -->
    <edge id="c05_C2" from="nC05" to="nC06" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 10045..10405 m, 80 km/h -->
    <edge id="c06" from="nC06" to="nC07" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 10405..10605 m, 80 km/h -->
    <edge id="d00" from="J2" to="nD01" numLanes="1" speed="16.67" length="400" allow="subway" spreadType="center"/> <!-- 8100..8500 m, 60 km/h -->
    <edge id="d01" from="nD01" to="nD02" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 8500..8895 m, 80 km/h -->
    <edge id="d02_D1" from="nD02" to="nD03" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 8895..9255 m, 80 km/h -->
    <edge id="d03" from="nD03" to="nD04" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 9255..9650 m, 80 km/h -->
    <edge id="d04" from="nD04" to="nD05" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 9650..10045 m, 80 km/h -->
    <edge id="d05_D2" from="nD05" to="nD06" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 10045..10405 m, 80 km/h -->
    <edge id="d06" from="nD06" to="nD07" numLanes="1" speed="22.22" allow="subway" spreadType="center"/> <!-- 10405..10605 m, 80 km/h -->
</edges>

<?xml version="1.0" encoding="utf-8"?>
<!-- One chart, two profiles: the input TableHeight of ApproachTable has a default of 900 for
     TableHeightSimulation and 800 for TableHeightReal, and none for Root
     (data/TableHeight/StatechartProfiles-TableHeight.xml). -->
<StatechartTests>
	<StatechartTest name="SimulationTableIs900" group="source/TableHeight/statecharts/TableHeightGroup/TableHeightGroup.scgxml" state="ApproachTable" profile="TableHeightSimulation" timeoutMs="20000">
		<ExpectEndState name="Success"/>
		<ExpectOutput name="PlaceHeight" value="900"/>
		<ExpectVisits state="ApproachTable" count="1"/>
	</StatechartTest>
	<StatechartTest name="RealTableIs800" group="source/TableHeight/statecharts/TableHeightGroup/TableHeightGroup.scgxml" state="ApproachTable" profile="TableHeightReal" timeoutMs="20000">
		<ExpectEndState name="Success"/>
		<ExpectOutput name="PlaceHeight" value="800"/>
	</StatechartTest>
	<StatechartTest name="InputOverridesTheProfile" group="source/TableHeight/statecharts/TableHeightGroup/TableHeightGroup.scgxml" state="ApproachTable" profile="TableHeightReal" timeoutMs="20000">
		<Input name="TableHeight" value="742.5"/>
		<ExpectEndState name="Success"/>
		<ExpectOutput name="PlaceHeight" value="742.5"/>
	</StatechartTest>
	<StatechartTest name="RootHasNoTableHeight" group="source/TableHeight/statecharts/TableHeightGroup/TableHeightGroup.scgxml" state="ApproachTable" timeoutMs="20000">
		<ExpectOutcome value="failed"/>
		<ExpectEvent name="Failure"/>
	</StatechartTest>
</StatechartTests>

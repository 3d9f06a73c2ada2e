<?xml version="1.0" encoding="utf-8"?>
<!-- Tests that pass: the counter loop, and the utility group found by its name. -->
<StatechartTests>
	<StatechartTest name="CountsToThree" group="../../../../examples/CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml" state="CountTo" timeoutMs="20000">
		<Input name="max" value="3"/>
		<ExpectEndState name="Done"/>
		<ExpectEvent name="Success"/>
		<ExpectOutput name="count" value="3"/>
		<ExpectVisits state="CountTo/Count" count="3"/>
	</StatechartTest>
	<StatechartTest name="ComparesNumbers" group="SccUtility" state="Compare" timeoutMs="20000">
		<Input name="a" value="2.5"/>
		<Input name="b" value="1"/>
		<ExpectEndState name="Greater"/>
		<ExpectEvent name="Greater"/>
	</StatechartTest>
</StatechartTests>

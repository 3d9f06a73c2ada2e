<?xml version="1.0" encoding="utf-8"?>
<!-- The counter loop of the paper, XML only: the utility state Counter (in the offerer of
     SccUtility) loops on itself, its output mapped back to its input, until it reaches max.
     Run with: scc test examples/CounterLoop -->
<StatechartTests>
	<StatechartTest name="CountsToThree" group="source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml" state="CountTo" timeoutMs="20000">
		<Input name="max" value="3"/>
		<ExpectEndState name="Done"/>
		<ExpectEvent name="Success"/>
		<ExpectOutput name="count" value="3"/>
		<ExpectVisits state="CountTo/Count" count="3"/>
	</StatechartTest>
	<StatechartTest name="CountsToTheDefault" group="source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml" state="CountTo" timeoutMs="20000">
		<ExpectEndState name="Done"/>
		<ExpectOutput name="count" value="10"/>
		<ExpectVisits state="Count" count="10"/>
	</StatechartTest>
	<StatechartTest name="CountsInOneProcess" group="source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml" state="CountTo" timeoutMs="20000" singleProcess="yes">
		<Input name="max" value="1000"/>
		<ExpectEndState name="Done"/>
		<ExpectOutput name="count" value="1000"/>
		<ExpectVisits state="Count" count="1000"/>
	</StatechartTest>
</StatechartTests>

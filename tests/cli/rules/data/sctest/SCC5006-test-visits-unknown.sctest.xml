<?xml version="1.0" encoding="utf-8"?>
<StatechartTests>
	<PackagePath dir="../../../../../examples/BreakHierarchy"/>
	<StatechartTest name="Counts" group="../../../../../examples/CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml" state="CountTo">
		<ExpectVisits state="CountTo/Counter" count="3"/>
		<ExpectVisits state="Done" count="1"/>
	</StatechartTest>
	<StatechartTest name="CallsMission" group="../../../test/data/RemoteCaller/source/RemoteCaller/statecharts/CallerGroup/CallerGroup.scgxml" state="Caller">
		<ExpectVisits state="Inner" count="1"/>
		<ExpectVisits state="Inner/Work/Doing" count="1"/>
	</StatechartTest>
	<StatechartTest name="CallsMissionInOneProcess" group="../../../test/data/RemoteCaller/source/RemoteCaller/statecharts/CallerGroup/CallerGroup.scgxml" state="Caller" singleProcess="yes">
		<ExpectVisits state="Caller/Inner/Work/Doing" count="1"/>
		<ExpectVisits state="LongWait" count="1"/>
	</StatechartTest>
</StatechartTests>

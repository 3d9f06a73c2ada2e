<?xml version="1.0" encoding="utf-8"?>
<!-- Step waits ten minutes in its substate LongWait; the test gives it 300 ms. -->
<StatechartTests>
	<StatechartTest name="StepHangs" group="../../../../examples/BreakHierarchy/source/BreakHierarchy/statecharts/BreakHierarchyGroup/BreakHierarchyGroup.scgxml" state="Step" timeoutMs="300">
		<ExpectEndState name="Done"/>
	</StatechartTest>
	<StatechartTest name="StepTimesOutAsExpected" group="../../../../examples/BreakHierarchy/source/BreakHierarchy/statecharts/BreakHierarchyGroup/BreakHierarchyGroup.scgxml" state="Step" timeoutMs="300">
		<ExpectOutcome value="timedOut"/>
		<ExpectVisits state="LongWait" count="1"/>
	</StatechartTest>
</StatechartTests>

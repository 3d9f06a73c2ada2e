<?xml version="1.0" encoding="utf-8"?>
<!-- Step waits ten minutes in LongWait; the test would give it a minute. -->
<StatechartTests>
	<StatechartTest name="StepWaits" group="../../../../examples/BreakHierarchy/source/BreakHierarchy/statecharts/BreakHierarchyGroup/BreakHierarchyGroup.scgxml" state="Step" timeoutMs="60000">
		<ExpectEndState name="Done"/>
	</StatechartTest>
	<StatechartTest name="NeverStarted" group="../../../../examples/BreakHierarchy/source/BreakHierarchy/statecharts/BreakHierarchyGroup/BreakHierarchyGroup.scgxml" state="Step" timeoutMs="60000">
		<ExpectEndState name="Done"/>
	</StatechartTest>
</StatechartTests>

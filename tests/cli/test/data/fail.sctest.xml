<?xml version="1.0" encoding="utf-8"?>
<!-- Each test expects something its run does not show. -->
<StatechartTests>
	<PackagePath dir="../../../../examples/BreakHierarchy"/>
	<StatechartTest name="WrongOutput" group="../../../../examples/CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml" state="CountTo" timeoutMs="20000">
		<Input name="max" value="3"/>
		<ExpectEndState name="Done"/>
		<ExpectOutput name="count" value="4"/>
	</StatechartTest>
	<StatechartTest name="WrongVisits" group="../../../../examples/CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml" state="CountTo" timeoutMs="20000">
		<Input name="max" value="3"/>
		<ExpectVisits state="Count" count="5"/>
	</StatechartTest>
	<StatechartTest name="WrongEndState" group="../../../../examples/BreakHierarchy/source/BreakHierarchy/statecharts/BreakHierarchyGroup/BreakHierarchyGroup.scgxml" state="Mission" timeoutMs="20000">
		<ExpectEndState name="Completed"/>
		<ExpectEvent name="Success"/>
	</StatechartTest>
	<StatechartTest name="FailsWithAReason" group="SccUtility" state="Fail" timeoutMs="20000">
		<Input name="reason" value='"the gripper is empty"'/>
		<ExpectEndState name="Failure"/>
	</StatechartTest>
	<StatechartTest name="WrongEndStateOnFailure" group="RemoteCaller/source/RemoteCaller/statecharts/CallerGroup/CallerGroup.scgxml" state="Caller" timeoutMs="20000">
		<ExpectEndState name="Done"/>
	</StatechartTest>
</StatechartTests>

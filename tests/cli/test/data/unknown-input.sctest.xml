<?xml version="1.0" encoding="utf-8"?>
<!-- One good test and one with an input the state does not have: nothing runs. -->
<StatechartTests>
	<StatechartTest name="CountsToOne" group="../../../../examples/CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml" state="CountTo" timeoutMs="20000">
		<Input name="max" value="1"/>
		<ExpectOutput name="count" value="1"/>
	</StatechartTest>
	<StatechartTest name="CountsToFour" group="../../../../examples/CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml" state="CountTo" timeoutMs="20000">
		<Input name="maxCount" value="4"/>
		<ExpectOutput name="count" value="4"/>
	</StatechartTest>
</StatechartTests>

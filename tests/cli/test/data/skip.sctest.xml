<?xml version="1.0" encoding="utf-8"?>
<!-- A test that is not run yet: its state does not exist, and it is not checked. -->
<StatechartTests>
	<StatechartTest name="CountsDown" group="../../../../examples/CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml" state="CountDown" skip="CountDown is not written yet">
		<ExpectOutput name="count" value="0"/>
	</StatechartTest>
	<StatechartTest name="CountsToTwo" group="../../../../examples/CounterLoop/source/CounterLoop/statecharts/CounterLoopGroup/CounterLoopGroup.scgxml" state="CountTo" timeoutMs="20000">
		<Input name="max" value="2"/>
		<ExpectOutput name="count" value="2"/>
	</StatechartTest>
</StatechartTests>

<?xml version="1.0" encoding="utf-8"?>
<!-- Crash recovery: CrashingRemoteState runs in the offerer of CrashTestRemoteGroup and kills
     it (a segfault, an abort); each crash is a Failure in the caller within milliseconds, scc run
     restarts the offerer, and the next entry works again. -->
<StatechartTests>
	<StatechartTest name="RecoversFromThreeSegfaults" group="source/CrashTest/statecharts/CrashTestGroup/CrashTestGroup.scgxml" state="CrashTestMain" timeoutMs="60000">
		<Input name="rounds" value="3"/>
		<ExpectEndState name="Recovered"/>
		<ExpectEvent name="Success"/>
		<ExpectOutput name="failures" value="3"/>
		<ExpectVisits state="CrashingRemoteState" count="3"/>
		<ExpectVisits state="Recover" count="3"/>
	</StatechartTest>
	<StatechartTest name="RecoversFromAnAbort" group="source/CrashTest/statecharts/CrashTestGroup/CrashTestGroup.scgxml" state="CrashTestMain" timeoutMs="60000">
		<Input name="rounds" value="1"/>
		<Input name="mode" value='"abort"'/>
		<ExpectEndState name="Recovered"/>
		<ExpectOutput name="failures" value="1"/>
		<ExpectVisits state="CrashTestMain/CrashingRemoteState" count="1"/>
	</StatechartTest>
</StatechartTests>

<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Visit" uuid="5CC0F022-0000-4000-8000-00000000A101" width="600" height="400" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<RemoteState name="Away" refuuid="5CC0F022-0000-4000-8000-00000000A002" proxyName="MonitorGroupRemoteStateOfferer" left="60" top="100" boundingSquareSize="250"/>
		<EndState name="Back" event="Success" left="420" top="150" boundingSquareSize="120"/>
	</Substates>
	<Events>
		<Event name="Success"/>
	</Events>
	<StartState substateName="Away">
		<ParameterMappings/>
	</StartState>
	<Transitions>
		<Transition from="Away" to="Back" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

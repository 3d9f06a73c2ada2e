<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Caller" uuid="5C7E5700-0000-4000-8000-000000000001" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<RemoteState name="Inner" refuuid="4C822BC6-7CE2-4062-B319-232C239708E9" proxyName="BreakHierarchyGroupRemoteStateOfferer" left="100" top="200" boundingSquareSize="200"/>
		<EndState name="Done" event="Success" left="500" top="100" boundingSquareSize="200"/>
		<EndState name="Stopped" event="Failure" left="500" top="350" boundingSquareSize="200"/>
	</Substates>
	<Events/>
	<StartState substateName="Inner">
		<ParameterMappings/>
	</StartState>
	<Transitions>
		<Transition from="Inner" to="Done" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Inner" to="Stopped" eventName="Aborted">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Inner" to="Stopped" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

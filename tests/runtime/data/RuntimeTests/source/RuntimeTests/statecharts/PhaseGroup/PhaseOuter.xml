<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="PhaseOuter" uuid="7AA7AF95-26F9-49B2-8E1C-98D00DC71618" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<LocalState name="Inner" refuuid="624794C9-40B1-4A8D-93F7-82E4814CC3FB" left="100" top="200" boundingSquareSize="100"/>
		<EndState name="Interrupted" event="Interrupted" left="250" top="200" boundingSquareSize="100"/>
		<EndState name="Success" event="Success" left="400" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events/>
	<StartState substateName="Inner">
		<ParameterMappings/>
	</StartState>
	<Transitions>
		<Transition from="Inner" to="Interrupted" eventName="Interrupt">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Inner" to="Success" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>


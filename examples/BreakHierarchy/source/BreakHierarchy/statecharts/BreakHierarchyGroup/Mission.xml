<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Mission" uuid="4C822BC6-7CE2-4062-B319-232C239708E9" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<EndState name="Aborted" event="Aborted" left="500" top="100" boundingSquareSize="200"/>
		<EndState name="Completed" event="Success" left="500" top="350" boundingSquareSize="200"/>
		<LocalState name="Work" refuuid="B0B3925F-64C8-48AF-AEE0-655C7451B94C" left="100" top="200" boundingSquareSize="200"/>
	</Substates>
	<Events/>
	<StartState substateName="Work">
		<ParameterMappings/>
	</StartState>
	<Transitions>
		<Transition from="Work" to="Aborted" eventName="Abort">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Work" to="Completed" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>


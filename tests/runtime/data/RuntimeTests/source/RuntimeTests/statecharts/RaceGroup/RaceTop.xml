<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="RaceTop" uuid="EF2D4CDB-34FD-40D9-9EE6-1F967B2DCD21" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<LocalState name="A" refuuid="9DEFE87D-8CD1-4FA3-84AE-F2D669E5AF75" left="100" top="200" boundingSquareSize="100"/>
		<LocalState name="B" refuuid="9DEFE87D-8CD1-4FA3-84AE-F2D669E5AF75" left="250" top="200" boundingSquareSize="100"/>
		<EndState name="Done" event="Success" left="400" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events/>
	<StartState substateName="A">
		<ParameterMappings/>
	</StartState>
	<Transitions>
		<Transition from="A" to="B" eventName="Go">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="B" to="B" eventName="Go">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="A" to="Done" eventName="Stop">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="B" to="Done" eventName="Stop">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>


<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Deep" uuid="EED70331-8323-4E5E-B4A9-16B24E1CE62A" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<EndState name="Done" event="Success" left="100" top="200" boundingSquareSize="100"/>
		<LocalState name="Outer" refuuid="6A202CCD-7BFC-4742-A711-3AB6BA40C5C9" left="250" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events/>
	<StartState substateName="Outer">
		<ParameterMappings/>
	</StartState>
	<Transitions>
		<Transition from="Outer" to="Done" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>


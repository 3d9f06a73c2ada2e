<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Mid1" uuid="6A202CCD-7BFC-4742-A711-3AB6BA40C5C9" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<EndState name="Done" event="Success" left="100" top="200" boundingSquareSize="100"/>
		<LocalState name="Inner" refuuid="877CB1CF-5B64-49FF-9E2B-6AF7AE227BF1" left="250" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events/>
	<StartState substateName="Inner">
		<ParameterMappings/>
	</StartState>
	<Transitions>
		<Transition from="Inner" to="Done" eventName="Never">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>


<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Loop" uuid="BAD1A2B3-0000-4000-8000-000000000010" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<EndState name="Done" event="Done" left="500" top="100" boundingSquareSize="100"/>
		<LocalState name="Again" refuuid="BAD1A2B3-0000-4000-8000-000000000010" left="100" top="100" boundingSquareSize="100"/>
	</Substates>
	<Events>
		<Event name="Done"/>
	</Events>
	<StartState substateName="Again">
		<ParameterMappings/>
	</StartState>
	<Transitions>
		<Transition from="Again" to="Done" eventName="Done">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Again" to="Done" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>


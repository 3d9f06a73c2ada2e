<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Main" uuid="BAD1A2B3-0000-4000-8000-000000000030" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<!-- the substates before the refactoring:
	<Substates>
		<LocalState name="Step" refuuid="BAD1A2B3-0000-4000-8000-000000000031"/>
	</Substates>
	-->
	<Substates>
		<EndState name="Done" event="Done"/>
		<LocalState name="Step" refuuid="BAD1A2B3-0000-4000-8000-000000000099"/>
	</Substates>
	<Events>
		<Event name="Done"/>
	</Events>
	<StartState substateName="Step">
		<ParameterMappings/>
	</StartState>
	<Transitions/>
</State>


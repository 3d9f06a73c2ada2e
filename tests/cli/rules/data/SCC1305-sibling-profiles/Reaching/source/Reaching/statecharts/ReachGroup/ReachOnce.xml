<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="ReachOnce" uuid="0B7E55C2-8D2A-4F0E-9C6B-5A1D2E3F4A02" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<LocalState name="Reach" refuuid="0B7E55C2-8D2A-4F0E-9C6B-5A1D2E3F4A01" left="40" top="100" boundingSquareSize="200"/>
		<EndState name="Success" event="Success" left="400" top="100" boundingSquareSize="200"/>
	</Substates>
	<Events>
		<Event name="Success"/>
	</Events>
	<StartState substateName="Reach">
		<ParameterMappings/>
	</StartState>
	<Transitions>
		<Transition from="Reach" to="Success" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>


<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Patience" uuid="5CC0F022-0000-4000-8000-00000000A003" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<EndState name="Done" event="Success" left="540" top="250" boundingSquareSize="150"/>
		<LocalState name="Inner" refuuid="5CC0F022-0000-4000-8000-00000000A001" left="60" top="250" boundingSquareSize="150"/>
		<LocalState name="Later" refuuid="5CC0F022-0000-4000-8000-00000000A001" left="300" top="250" boundingSquareSize="150"/>
	</Substates>
	<Events>
		<Event name="Success"/>
		<Event name="TooLate">
			<Description>Raised by the timeout below: 2 s of statechart time after the entry</Description>
		</Event>
	</Events>
	<StartState substateName="Inner">
		<ParameterMappings/>
	</StartState>
	<Transitions>
		<Transition from="Inner" to="Later" eventName="Next">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Later" to="Done" eventName="Next">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
	<Timeout event="TooLate" ms="2000"/>
</State>


<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="PhaseInner" uuid="624794C9-40B1-4A8D-93F7-82E4814CC3FB" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<EndState name="Done" event="Success" left="100" top="200" boundingSquareSize="100"/>
		<LocalState name="Leaf" refuuid="76A7E27D-840D-4344-8AD2-7A311506B34E" left="250" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events>
		<Event name="Interrupt"/>
	</Events>
	<StartState substateName="Leaf">
		<ParameterMappings/>
	</StartState>
	<Transitions>
		<Transition from="Leaf" to="Done" eventName="Finished">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
	<Timeout event="Interrupt" ms="30"/>
</State>


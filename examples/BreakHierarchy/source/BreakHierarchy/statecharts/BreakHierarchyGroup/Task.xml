<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Task" uuid="B0B3925F-64C8-48AF-AEE0-655C7451B94C" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<LocalState name="Doing" refuuid="0B0A2AA4-1D0A-4F00-9C26-681B9E94C36E" left="100" top="200" boundingSquareSize="200"/>
		<EndState name="Done" event="Success" left="500" top="200" boundingSquareSize="200"/>
	</Substates>
	<Events>
		<Event name="Abort">
			<Description>Fired by the timeout below while the task is still running</Description>
		</Event>
	</Events>
	<StartState substateName="Doing">
		<ParameterMappings/>
	</StartState>
	<Transitions>
		<Transition from="Doing" to="Done" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
	<Timeout event="Abort" ms="50"/>
</State>


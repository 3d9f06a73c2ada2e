<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="GraspTwice" uuid="6E0C1A47-3B8E-4E6B-9A51-0F5C3C7A1B02" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<LocalState name="First" refuuid="6E0C1A47-3B8E-4E6B-9A51-0F5C3C7A1B01" left="40" top="100" boundingSquareSize="200"/>
		<LocalState name="Second" refuuid="6E0C1A47-3B8E-4E6B-9A51-0F5C3C7A1B01" left="280" top="100" boundingSquareSize="200"/>
		<LocalState name="Third" refuuid="6E0C1A47-3B8E-4E6B-9A51-0F5C3C7A1B01" left="520" top="100" boundingSquareSize="200"/>
		<EndState name="Success" event="Success" left="520" top="380" boundingSquareSize="200"/>
	</Substates>
	<Events>
		<Event name="Success"/>
	</Events>
	<StartState substateName="First">
		<ParameterMappings/>
	</StartState>
	<Transitions>
		<Transition from="First" to="Second" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Second" to="Third" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Third" to="Success" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>


<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="SlowTop" uuid="866BDA0A-39B6-44B1-A581-8A0FEDD62856" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters>
		<Parameter name="result" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<EndState name="Late" event="Late" left="100" top="200" boundingSquareSize="100"/>
		<EndState name="Success" event="Success" left="250" top="200" boundingSquareSize="100"/>
		<LocalState name="Work" refuuid="72F01C1A-D7BE-4C15-963B-69D06DE82D40" left="400" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events/>
	<StartState substateName="Work">
		<ParameterMappings/>
	</StartState>
	<Transitions>
		<Transition from="Work" to="Late" eventName="TooSlow">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="result" to="result"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
		<Transition from="Work" to="Success" eventName="Finished">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="result" to="result"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
	</Transitions>
</State>


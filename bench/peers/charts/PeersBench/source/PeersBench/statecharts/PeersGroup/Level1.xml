<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Level1" uuid="52E288F5-0156-4636-A0D0-A7125FA1C6A3" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="max" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="value" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="value" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<LocalState name="L2" refuuid="909B5D4F-8DA5-4ACA-B3E6-412179C7FDCF" left="100" top="200" boundingSquareSize="200"/>
		<EndState name="Max" event="MaxReached" left="500" top="350" boundingSquareSize="100"/>
		<EndState name="Next" event="Next" left="500" top="100" boundingSquareSize="100"/>
	</Substates>
	<Events/>
	<StartState substateName="L2">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="max" to="max"/>
			<ParameterMapping sourceType="Parent" from="value" to="value"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="L2" to="Next" eventName="Next">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="value" to="value"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
		<Transition from="L2" to="Max" eventName="MaxReached">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="value" to="value"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
	</Transitions>
</State>


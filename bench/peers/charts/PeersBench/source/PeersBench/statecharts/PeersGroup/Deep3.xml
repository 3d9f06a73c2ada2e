<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Deep3" uuid="8AD8164A-B32E-4B79-A250-357DE0C660F0" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="max" type="::armarx::IntVariantData" docType="int" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":10}}' docValue="10"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="count" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<EndState name="Done" event="Success" left="500" top="200" boundingSquareSize="100"/>
		<LocalState name="L1" refuuid="52E288F5-0156-4636-A0D0-A7125FA1C6A3" left="100" top="200" boundingSquareSize="200"/>
	</Substates>
	<Events/>
	<StartState substateName="L1">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="max" to="max"/>
			<ParameterMapping sourceType="Value" from="" to="value" value='0'/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="L1" to="L1" eventName="Next">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="max" to="max"/>
				<ParameterMapping sourceType="Output" from="value" to="value"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="L1" to="Done" eventName="MaxReached">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="value" to="count"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
	</Transitions>
</State>


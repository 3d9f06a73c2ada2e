<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="PlainTop" uuid="0C7D5E2A-9B4F-4E8A-A1D3-6F2C8B9E4A22" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="n" type="::armarx::IntVariantData" docType="int" optional="no"/>
		<Parameter name="opt" type="::armarx::IntVariantData" docType="int" optional="yes"/>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<LocalState name="A" refuuid="5B0E8C36-3F0B-4C43-9E61-0A7B2F1B6C11" left="100" top="200" boundingSquareSize="100"/>
		<LocalState name="B" refuuid="5B0E8C36-3F0B-4C43-9E61-0A7B2F1B6C11" left="250" top="200" boundingSquareSize="100"/>
		<EndState name="Done" event="Success" left="400" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events/>
	<StartState substateName="A">
		<ParameterMappings>
			<ParameterMapping sourceType="Value" from="" to="x" value='1'/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="A" to="B" eventName="Go">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="n" to="x"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="B" to="B" eventName="Go">
			<ParameterMappings>
				<ParameterMapping sourceType="Value" from="" to="x" value='2'/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="B" to="A" eventName="Back">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="opt" to="x"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="A" to="Done" eventName="Back">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="A" to="Done" eventName="Stop">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="B" to="Done" eventName="Stop">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Chain" uuid="1CE00000-0000-4000-8000-000000000004" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters>
		<Parameter name="count" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<EndState name="Done" event="Done" left="800" top="200" boundingSquareSize="60"/>
		<LocalState name="S0" refuuid="1CE00000-0000-4000-8000-000000000101" left="100" top="200" boundingSquareSize="60"/>
		<LocalState name="S1" refuuid="1CE00000-0000-4000-8000-000000000102" left="180" top="200" boundingSquareSize="60"/>
		<LocalState name="S2" refuuid="1CE00000-0000-4000-8000-000000000103" left="260" top="200" boundingSquareSize="60"/>
		<LocalState name="S3" refuuid="1CE00000-0000-4000-8000-000000000104" left="340" top="200" boundingSquareSize="60"/>
		<LocalState name="S4" refuuid="1CE00000-0000-4000-8000-000000000105" left="420" top="200" boundingSquareSize="60"/>
		<LocalState name="S5" refuuid="1CE00000-0000-4000-8000-000000000106" left="500" top="200" boundingSquareSize="60"/>
		<LocalState name="S6" refuuid="1CE00000-0000-4000-8000-000000000107" left="580" top="200" boundingSquareSize="60"/>
		<LocalState name="S7" refuuid="1CE00000-0000-4000-8000-000000000108" left="660" top="200" boundingSquareSize="60"/>
	</Substates>
	<Events/>
	<StartState substateName="S0">
		<ParameterMappings>
			<ParameterMapping sourceType="Value" to="count" from="" value="0"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="S0" to="S1" eventName="E1">
			<ParameterMappings>
				<ParameterMapping sourceType="Output" from="count" to="count"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="S1" to="S2" eventName="E2">
			<ParameterMappings>
				<ParameterMapping sourceType="Output" from="count" to="count"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="S2" to="S3" eventName="E3">
			<ParameterMappings>
				<ParameterMapping sourceType="Output" from="count" to="count"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="S3" to="S4" eventName="E4">
			<ParameterMappings>
				<ParameterMapping sourceType="Output" from="count" to="count"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="S4" to="S5" eventName="E5">
			<ParameterMappings>
				<ParameterMapping sourceType="Output" from="count" to="count"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="S5" to="S6" eventName="E6">
			<ParameterMappings>
				<ParameterMapping sourceType="Output" from="count" to="count"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="S6" to="S7" eventName="E7">
			<ParameterMappings>
				<ParameterMapping sourceType="Output" from="count" to="count"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="S7" to="Done" eventName="E8">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="count" to="count"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
	</Transitions>
</State>

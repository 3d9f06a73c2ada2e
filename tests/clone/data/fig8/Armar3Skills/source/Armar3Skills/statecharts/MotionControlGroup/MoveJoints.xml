<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="MoveJoints" uuid="A3000000-0000-4000-8000-000000000011" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="steps" type="::armarx::IntVariantData" docType="int" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":3}}' docValue="3"/>
			<DefaultValue profile="Armar3Simulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":2}}' docValue="2"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="reached" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<EndState name="Done" event="Success" left="500" top="200" boundingSquareSize="200"/>
		<RemoteState name="Step" refuuid="5CC0A17E-0000-4000-8000-000000000002" proxyName="SccUtilityRemoteStateOfferer" left="100" top="200" boundingSquareSize="200"/>
	</Substates>
	<Events/>
	<StartState substateName="Step">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="steps" to="max"/>
			<ParameterMapping sourceType="Value" from="" to="value" value='0'/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Step" to="Done" eventName="MaxReached">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="value" to="reached"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
		<Transition from="Step" to="Step" eventName="Continue">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="steps" to="max"/>
				<ParameterMapping sourceType="Output" from="value" to="value"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
			<SupportPoints>
				<SupportPoint posX="200" posY="120"/>
			</SupportPoints>
		</Transition>
	</Transitions>
</State>


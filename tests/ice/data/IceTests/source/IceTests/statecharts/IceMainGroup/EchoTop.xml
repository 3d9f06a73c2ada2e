<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="EchoTop" uuid="1CE00000-0000-4000-8000-000000000022" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="n" type="::armarx::IntVariantData" docType="int" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":21}}' docValue="21"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="result" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<RemoteState name="Echo" refuuid="1CE00000-0000-4000-8000-000000000001" proxyName="IceRemoteGroupRemoteStateOfferer" left="100" top="200" boundingSquareSize="200"/>
		<EndState name="Success" event="Success" left="500" top="200" boundingSquareSize="200"/>
	</Substates>
	<Events/>
	<StartState substateName="Echo">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="n" to="n"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Echo" to="Success" eventName="Done">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="doubled" to="result"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
	</Transitions>
</State>

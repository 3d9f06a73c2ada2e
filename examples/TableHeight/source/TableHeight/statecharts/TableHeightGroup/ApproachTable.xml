<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="ApproachTable" uuid="9A32B572-5C8D-4958-B780-1A7B6D1E1261" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="TableHeight" type="::armarx::FloatVariantData" docType="float" optional="no">
			<DefaultValue profile="TableHeightSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":900.0}}' docValue="900"/>
			<DefaultValue profile="TableHeightReal" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":800.0}}' docValue="800"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="PlaceHeight" type="::armarx::FloatVariantData" docType="float" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<RemoteState name="Settle" refuuid="5CC0A17E-0000-4000-8000-000000000001" proxyName="SccUtilityRemoteStateOfferer" left="100" top="200" boundingSquareSize="200"/>
		<EndState name="Success" event="Success" left="500" top="200" boundingSquareSize="200"/>
	</Substates>
	<Events/>
	<StartState substateName="Settle">
		<ParameterMappings>
			<ParameterMapping sourceType="Value" from="" to="durationMs" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":1}}'/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Settle" to="Success" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Parent" from="TableHeight" to="PlaceHeight"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
	</Transitions>
</State>


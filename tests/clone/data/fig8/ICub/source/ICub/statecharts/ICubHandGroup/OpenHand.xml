<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="OpenHand" uuid="1C0B0000-0000-4000-8000-000000000001" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="durationMs" type="::armarx::IntVariantData" docType="int" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":5}}' docValue="5"/>
		</Parameter>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<EndState name="Success" event="Success" left="500" top="200" boundingSquareSize="200"/>
		<RemoteState name="Wait" refuuid="5CC0A17E-0000-4000-8000-000000000001" proxyName="SccUtilityRemoteStateOfferer" left="80" top="200" boundingSquareSize="200"/>
	</Substates>
	<Events/>
	<StartState substateName="Wait">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="durationMs" to="durationMs"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Wait" to="Success" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>


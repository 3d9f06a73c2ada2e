<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Main" uuid="D0D0D0D0-0000-4000-8000-000000000001" width="800" height="600" type="Normal State">
	<InputParameters/>
	<OutputParameters>
		<Parameter name="result" type="::armarx::StringVariantData" docType="string" optional="yes"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<DynamicRemoteState name="Anywhere"/>
		<EndState name="Done" event="Success"/>
		<EndState name="Quote&quot;End\" event="Failure"/>
		<LocalState name="Say &quot;hi&quot; \o/" refuuid="D0D0D0D0-0000-4000-8000-000000000002"/>
	</Substates>
	<Events/>
	<StartState substateName="Say &quot;hi&quot; \o/">
		<ParameterMappings>
			<ParameterMapping sourceType="Value" from="" to="x" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":7}}'/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Say &quot;hi&quot; \o/" to="Anywhere" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Value" from="" to="proxyName" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"SccUtilityRemoteStateOfferer"}}'/>
				<ParameterMapping sourceType="Value" from="" to="stateName" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"a \"quoted\" \\ name"}}'/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Say &quot;hi&quot; \o/" to="Quote&quot;End\" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Anywhere" to="Done" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Anywhere" to="Quote&quot;End\" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>


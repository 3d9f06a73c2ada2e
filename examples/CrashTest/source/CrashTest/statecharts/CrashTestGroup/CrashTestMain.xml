<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="CrashTestMain" uuid="C4A5B7E5-0000-4000-8000-000000000001" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="afterMs" type="::armarx::IntVariantData" docType="int" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":5}}' docValue="5"/>
		</Parameter>
		<Parameter name="mode" type="::armarx::StringVariantData" docType="string" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"segfault"}}' docValue="segfault"/>
		</Parameter>
		<Parameter name="rounds" type="::armarx::IntVariantData" docType="int" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":3}}' docValue="3"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="failures" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters>
		<Parameter name="failures" type="::armarx::IntVariantData" docType="int" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":0}}' docValue="0"/>
		</Parameter>
	</LocalParameters>
	<Substates>
		<RemoteState name="CrashingRemoteState" refuuid="C4A5B7E5-0000-4000-8000-000000000002" proxyName="CrashTestRemoteGroupRemoteStateOfferer" left="100" top="200" boundingSquareSize="200"/>
		<RemoteState name="Recover" refuuid="5CC0A17E-0000-4000-8000-000000000002" proxyName="SccUtilityRemoteStateOfferer" left="400" top="200" boundingSquareSize="200"/>
		<EndState name="Recovered" event="Success" left="700" top="200" boundingSquareSize="200"/>
	</Substates>
	<Events/>
	<StartState substateName="CrashingRemoteState">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="afterMs" to="afterMs"/>
			<ParameterMapping sourceType="Parent" from="mode" to="mode"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="CrashingRemoteState" to="Recover" eventName="Failure">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="failures" to="value"/>
				<ParameterMapping sourceType="Parent" from="rounds" to="max"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Recover" to="CrashingRemoteState" eventName="Continue">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="afterMs" to="afterMs"/>
				<ParameterMapping sourceType="Parent" from="mode" to="mode"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal>
				<ParameterMapping sourceType="Output" from="value" to="failures"/>
			</ParameterMappingsToParentsLocal>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Recover" to="Recovered" eventName="MaxReached">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="value" to="failures"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
	</Transitions>
</State>

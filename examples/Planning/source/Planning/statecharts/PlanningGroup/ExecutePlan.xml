<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="ExecutePlan" uuid="9A11E000-0000-4000-8000-000000000001" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="plan" type="::armarx::SingleTypeVariantListBase(::armarx::StringVariantData)" docType="List(string)" optional="no">
			<DefaultValue value='{"array":[{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"MoveTo target=table"}},{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"Grasp object=cup"}},{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"MoveTo target=shelf"}},{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"Place object=cup height=0.8"}}],"type":"::armarx::SingleTypeVariantListBase"}' docValue="MoveTo target=table\nGrasp object=cup\nMoveTo target=shelf\nPlace object=cup height=0.8"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="stepsStarted" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters>
		<Parameter name="index" type="::armarx::IntVariantData" docType="int" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":0}}' docValue="0"/>
		</Parameter>
	</LocalParameters>
	<Substates>
		<EndState name="Done" event="Success" left="700" top="100" boundingSquareSize="150"/>
		<RemoteState name="NextStep" refuuid="9A11E000-0000-4000-8000-000000000011" proxyName="PlanningSkillsGroupRemoteStateOfferer" left="100" top="200" boundingSquareSize="200"/>
		<DynamicRemoteState name="RunStep" left="400" top="300" boundingSquareSize="200"/>
	</Substates>
	<Events/>
	<StartState substateName="NextStep">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="index" to="index"/>
			<ParameterMapping sourceType="Parent" from="plan" to="plan"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="NextStep" to="RunStep" eventName="Step">
			<ParameterMappings>
				<ParameterMapping sourceType="Output" from="height" to="height"/>
				<ParameterMapping sourceType="Output" from="object" to="object"/>
				<ParameterMapping sourceType="Output" from="proxyName" to="proxyName"/>
				<ParameterMapping sourceType="Output" from="stateName" to="stateName"/>
				<ParameterMapping sourceType="Output" from="target" to="target"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal>
				<ParameterMapping sourceType="Output" from="next" to="index"/>
			</ParameterMappingsToParentsLocal>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Parent" from="index" to="stepsStarted"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
		<Transition from="NextStep" to="Done" eventName="PlanDone">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="next" to="stepsStarted"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
		<Transition from="RunStep" to="NextStep" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="index" to="index"/>
				<ParameterMapping sourceType="Parent" from="plan" to="plan"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="SecondHandsPickAndPlace" uuid="6F3D6E97-9D64-408E-8741-AA1B090EC1A8" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="GraspName" type="::armarx::StringVariantData" docType="string" optional="no">
			<DefaultValue profile="Armar3Base" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"Grasp0"}}' docValue="Grasp0"/>
		</Parameter>
		<Parameter name="GraspPreposeName" type="::armarx::StringVariantData" docType="string" optional="no">
			<DefaultValue profile="Armar3Base" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"Grasp0Pre"}}' docValue="Grasp0Pre"/>
		</Parameter>
		<Parameter name="ObjectName" type="::armarx::StringVariantData" docType="string" optional="no">
			<DefaultValue profile="Armar3Base" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"RiceBox"}}' docValue="RiceBox"/>
		</Parameter>
		<Parameter name="PosFinal" type="::armarx::SingleTypeVariantListBase(::armarx::Vector3Base)" docType="List(Vector3)" optional="no">
			<DefaultValue profile="Armar3Base" value='{"array":[{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":5177.0,"y":3330.0,"z":-1.299999952316284}}}],"type":"::armarx::SingleTypeVariantListBase"}' docValue="5177\n3330\n-1.3"/>
		</Parameter>
		<Parameter name="PosPick" type="::armarx::SingleTypeVariantListBase(::armarx::Vector3Base)" docType="List(Vector3)" optional="no">
			<DefaultValue profile="Armar3Base" value='{"array":[{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":4018.0,"y":5230.0,"z":1.690000057220459}}}],"type":"::armarx::SingleTypeVariantListBase"}' docValue="4018\n5230\n1.69"/>
		</Parameter>
		<Parameter name="PosPlace" type="::armarx::SingleTypeVariantListBase(::armarx::Vector3Base)" docType="List(Vector3)" optional="no">
			<DefaultValue profile="Armar3Base" value='{"array":[{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":5232.0,"y":962.0,"z":3.069999933242798}}}],"type":"::armarx::SingleTypeVariantListBase"}' docValue="5232\n962\n3.07"/>
		</Parameter>
		<Parameter name="ResetSimObjectPose" type="::armarx::BoolVariantData" docType="bool" optional="no">
			<DefaultValue profile="Armar3Simulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::BoolVariantData","value":false}}' docValue="False"/>
		</Parameter>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<EndState name="Failure" event="Failure" left="575.449" top="120.4" boundingSquareSize="200"/>
		<RemoteState name="PickAndPlace" refuuid="FC59891F-E450-4BBF-9F21-36B95D7FC46B" proxyName="PickAndPlaceGroupRemoteStateOfferer" left="58.709" top="309.387" boundingSquareSize="200"/>
		<EndState name="Success" event="Success" left="577.44" top="342.115" boundingSquareSize="200"/>
	</Substates>
	<Events/>
	<StartState substateName="PickAndPlace">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="GraspName" to="GraspName"/>
			<ParameterMapping sourceType="Parent" from="GraspPreposeName" to="GraspPreposeName"/>
			<ParameterMapping sourceType="Parent" from="ObjectName" to="ObjectName"/>
			<ParameterMapping sourceType="Parent" from="PosFinal" to="PosFinal"/>
			<ParameterMapping sourceType="Parent" from="PosPick" to="PosPick"/>
			<ParameterMapping sourceType="Parent" from="PosPlace" to="PosPlace"/>
			<ParameterMapping sourceType="Parent" from="ResetSimObjectPose" to="ResetSimObjectPose"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="PickAndPlace" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
			<SupportPoints>
				<SupportPoint posX="417.079" posY="294.447"/>
			</SupportPoints>
		</Transition>
		<Transition from="PickAndPlace" to="Success" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
			<SupportPoints>
				<SupportPoint posX="418.074" posY="405.305"/>
			</SupportPoints>
		</Transition>
	</Transitions>
</State>


<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="PickAndPlaceAt" uuid="5C0B0104-0000-4000-8000-000000000104" width="1500" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="readyPose" type="::armarx::StringValueMapBase(::armarx::FloatVariantData)" docType="Map(float)" optional="no">
			<Description>The arm raised before the platform drives, so that it can reach over the table</Description>
			<DefaultValue value='{"map":{"Elbow L":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-0.57}},"Shoulder 1 L":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-1.0}},"Wrist 2 L":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}},"type":"::armarx::StringValueMapBase"}' docValue="Elbow L: -0.57\nShoulder 1 L: -1.0\nWrist 2 L: 0.0"/>
			<DefaultValue profile="YouBotSimulation" value='{"map":{"arm_joint_2":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}},"arm_joint_3":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.3}},"arm_joint_4":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.3}}},"type":"::armarx::StringValueMapBase"}' docValue="arm_joint_2: 0.0\narm_joint_3: 0.3\narm_joint_4: 0.3"/>
		</Parameter>
		<Parameter name="object" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The object to move</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"cube"}}' docValue="cube"/>
		</Parameter>
		<Parameter name="place" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>Where its centre goes (mm, global)</Description>
		</Parameter>
		<Parameter name="platformX" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>Where the platform stands at the table (mm, global)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":1000.0}}' docValue="1000.0"/>
			<DefaultValue profile="YouBotSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}' docValue="0.0"/>
		</Parameter>
		<Parameter name="platformY" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>Where the platform stands at the table (mm, global)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}' docValue="0.0"/>
			<DefaultValue profile="YouBotSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}' docValue="0.0"/>
		</Parameter>
		<Parameter name="platformYaw" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>The platform's heading at the table (rad)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}' docValue="0.0"/>
			<DefaultValue profile="YouBotSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}' docValue="0.0"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="heldObject" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>What the hand grasped</Description>
		</Parameter>
	</OutputParameters>
	<LocalParameters>
		<Parameter name="heldObject" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>From GraspObject</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":""}}' docValue=""/>
		</Parameter>
	</LocalParameters>
	<Substates>
		<RemoteState name="Ready" refuuid="5C0B0001-0000-4000-8000-0000000000A1" proxyName="MotionControlGroupRemoteStateOfferer" left="100" top="200" boundingSquareSize="120"/>
		<RemoteState name="Drive" refuuid="5C0B0006-0000-4000-8000-0000000000A6" proxyName="PlatformGroupRemoteStateOfferer" left="400" top="200" boundingSquareSize="120"/>
		<LocalState name="Pick" refuuid="5C0B0101-0000-4000-8000-000000000101" left="700" top="200" boundingSquareSize="120"/>
		<LocalState name="Put" refuuid="5C0B0102-0000-4000-8000-000000000102" left="1000" top="200" boundingSquareSize="120"/>
		<EndState name="Success" event="Success" left="1300" top="200" boundingSquareSize="100"/>
		<EndState name="Failure" event="Failure" left="1300" top="400" boundingSquareSize="100"/>
	</Substates>
	<Events>
		<Event name="Success">
			<Description>The skill did what it was asked</Description>
		</Event>
		<Event name="Failure">
			<Description>It could not (the event's reason says why)</Description>
		</Event>
	</Events>
	<StartState substateName="Ready">
		<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="readyPose" to="jointTargets"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Ready" to="Drive" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="platformX" to="x"/>
				<ParameterMapping sourceType="Parent" from="platformY" to="y"/>
				<ParameterMapping sourceType="Parent" from="platformYaw" to="yaw"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Drive" to="Pick" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="object" to="object"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Pick" to="Put" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="place" to="place"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal>
				<ParameterMapping sourceType="Output" from="heldObject" to="heldObject"/>
			</ParameterMappingsToParentsLocal>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Put" to="Success" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Parent" from="heldObject" to="heldObject"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
		<Transition from="Ready" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Drive" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Pick" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Put" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

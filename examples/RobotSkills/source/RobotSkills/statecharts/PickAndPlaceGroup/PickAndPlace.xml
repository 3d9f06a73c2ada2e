<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="PickAndPlace" uuid="5C0B0005-0000-4000-8000-0000000000A5" width="1600" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="grasp" type="::armarx::StringValueMapBase(::armarx::FloatVariantData)" docType="Map(float)" optional="no">
			<Description>The object between the fingers</Description>
			<DefaultValue value='{"map":{"arm_joint_1":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}},"arm_joint_2":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.721}},"arm_joint_3":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":1.497}},"arm_joint_4":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.923}},"arm_joint_5":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}},"type":"::armarx::StringValueMapBase"}' docValue="arm_joint_1: 0.0\narm_joint_2: 0.721\narm_joint_3: 1.497\narm_joint_4: 0.923\narm_joint_5: 0.0\n"/>
		</Parameter>
		<Parameter name="hand" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The hand that grasps it</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"Gripper"}}' docValue="Gripper"/>
		</Parameter>
		<Parameter name="object" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The object to move</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"cube"}}' docValue="cube"/>
		</Parameter>
		<Parameter name="place" type="::armarx::StringValueMapBase(::armarx::FloatVariantData)" docType="Map(float)" optional="no">
			<Description>The object on the table at the place</Description>
			<DefaultValue value='{"map":{"arm_joint_1":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-0.5}},"arm_joint_2":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.83}},"arm_joint_3":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":1.283}},"arm_joint_4":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":1.029}},"arm_joint_5":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}},"type":"::armarx::StringValueMapBase"}' docValue="arm_joint_1: -0.5\narm_joint_2: 0.83\narm_joint_3: 1.283\narm_joint_4: 1.029\narm_joint_5: 0.0\n"/>
		</Parameter>
		<Parameter name="preGrasp" type="::armarx::StringValueMapBase(::armarx::FloatVariantData)" docType="Map(float)" optional="no">
			<Description>Above the object</Description>
			<DefaultValue value='{"map":{"arm_joint_1":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}},"arm_joint_2":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.506}},"arm_joint_3":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":1.106}},"arm_joint_4":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":1.529}},"arm_joint_5":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}},"type":"::armarx::StringValueMapBase"}' docValue="arm_joint_1: 0.0\narm_joint_2: 0.506\narm_joint_3: 1.106\narm_joint_4: 1.529\narm_joint_5: 0.0\n"/>
		</Parameter>
		<Parameter name="prePlace" type="::armarx::StringValueMapBase(::armarx::FloatVariantData)" docType="Map(float)" optional="no">
			<Description>Above the place</Description>
			<DefaultValue value='{"map":{"arm_joint_1":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-0.5}},"arm_joint_2":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.662}},"arm_joint_3":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.852}},"arm_joint_4":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":1.628}},"arm_joint_5":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}},"type":"::armarx::StringValueMapBase"}' docValue="arm_joint_1: -0.5\narm_joint_2: 0.662\narm_joint_3: 0.852\narm_joint_4: 1.628\narm_joint_5: 0.0\n"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="heldObject" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>What the hand grasped</Description>
		</Parameter>
		<Parameter name="objectPosition" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>Where the object is at the end (mm)</Description>
		</Parameter>
	</OutputParameters>
	<LocalParameters>
		<Parameter name="heldObject" type="::armarx::StringVariantData" docType="string" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":""}}' docValue=""/>
		</Parameter>
	</LocalParameters>
	<Substates>
		<RemoteState name="Approach" refuuid="5C0B0001-0000-4000-8000-0000000000A1" proxyName="MotionControlGroupRemoteStateOfferer" left="380" top="200" boundingSquareSize="120"/>
		<RemoteState name="Carry" refuuid="5C0B0001-0000-4000-8000-0000000000A1" proxyName="MotionControlGroupRemoteStateOfferer" left="800" top="200" boundingSquareSize="120"/>
		<RemoteState name="Grasp" refuuid="5C0B0003-0000-4000-8000-0000000000A3" proxyName="HandGroupRemoteStateOfferer" left="520" top="200" boundingSquareSize="120"/>
		<RemoteState name="Lift" refuuid="5C0B0001-0000-4000-8000-0000000000A1" proxyName="MotionControlGroupRemoteStateOfferer" left="660" top="200" boundingSquareSize="120"/>
		<LocalState name="Locate" refuuid="5C0B0004-0000-4000-8000-0000000000A4" left="1360" top="200" boundingSquareSize="120"/>
		<RemoteState name="Lower" refuuid="5C0B0001-0000-4000-8000-0000000000A1" proxyName="MotionControlGroupRemoteStateOfferer" left="940" top="200" boundingSquareSize="120"/>
		<RemoteState name="MoveAbove" refuuid="5C0B0001-0000-4000-8000-0000000000A1" proxyName="MotionControlGroupRemoteStateOfferer" left="240" top="200" boundingSquareSize="120"/>
		<RemoteState name="OpenFirst" refuuid="5C0B0002-0000-4000-8000-0000000000A2" proxyName="HandGroupRemoteStateOfferer" left="100" top="200" boundingSquareSize="120"/>
		<RemoteState name="Release" refuuid="5C0B0002-0000-4000-8000-0000000000A2" proxyName="HandGroupRemoteStateOfferer" left="1080" top="200" boundingSquareSize="120"/>
		<RemoteState name="Retreat" refuuid="5C0B0001-0000-4000-8000-0000000000A1" proxyName="MotionControlGroupRemoteStateOfferer" left="1220" top="200" boundingSquareSize="120"/>
		<EndState name="Success" event="Success" left="1500" top="200" boundingSquareSize="100"/>
	</Substates>
	<Events/>
	<StartState substateName="OpenFirst">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="hand" to="hand"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="OpenFirst" to="MoveAbove" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="preGrasp" to="jointTargets"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="MoveAbove" to="Approach" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="grasp" to="jointTargets"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Approach" to="Grasp" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="hand" to="hand"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Grasp" to="Lift" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="preGrasp" to="jointTargets"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal>
				<ParameterMapping sourceType="Output" from="heldObject" to="heldObject"/>
			</ParameterMappingsToParentsLocal>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Lift" to="Carry" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="prePlace" to="jointTargets"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Carry" to="Lower" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="place" to="jointTargets"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Lower" to="Release" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="hand" to="hand"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Release" to="Retreat" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="prePlace" to="jointTargets"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Retreat" to="Locate" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="object" to="object"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Locate" to="Success" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="position" to="objectPosition"/>
				<ParameterMapping sourceType="Parent" from="heldObject" to="heldObject"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
	</Transitions>
</State>


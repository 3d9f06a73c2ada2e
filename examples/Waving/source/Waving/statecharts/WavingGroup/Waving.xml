<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Waving" uuid="5C0B00B1-0000-4000-8000-0000000000B1" width="1200" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="finalPose" type="::armarx::StringValueMapBase(::armarx::FloatVariantData)" docType="Map(float)" optional="no">
			<Description>The arm down again at the end</Description>
			<DefaultValue profile="YouBotSimulation" value='{"map":{"arm_joint_2":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}},"arm_joint_3":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}},"arm_joint_4":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}},"type":"::armarx::StringValueMapBase"}' docValue="arm_joint_2: 0.0\narm_joint_3: 0.0\narm_joint_4: 0.0\n"/>
			<DefaultValue profile="ArmarSimulation" value='{"map":{"Shoulder 1 L":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}},"Shoulder 2 L":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}},"Elbow L":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-0.9}}},"type":"::armarx::StringValueMapBase"}' docValue="Elbow L: -0.9\nShoulder 1 L: 0.0\nShoulder 2 L: 0.0\n"/>
		</Parameter>
		<Parameter name="initPose" type="::armarx::StringValueMapBase(::armarx::FloatVariantData)" docType="Map(float)" optional="no">
			<Description>The arm raised, ready to wave</Description>
			<DefaultValue profile="YouBotSimulation" value='{"map":{"arm_joint_2":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}},"arm_joint_3":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.4}},"arm_joint_4":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}},"type":"::armarx::StringValueMapBase"}' docValue="arm_joint_2: 0.0\narm_joint_3: 0.4\narm_joint_4: 0.0\n"/>
			<DefaultValue profile="ArmarSimulation" value='{"map":{"Shoulder 1 L":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-1.2}},"Shoulder 2 L":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.4}},"Elbow L":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-0.9}}},"type":"::armarx::StringValueMapBase"}' docValue="Elbow L: -0.9\nShoulder 1 L: -1.2\nShoulder 2 L: 0.4\n"/>
		</Parameter>
		<Parameter name="waveIn" type="::armarx::StringValueMapBase(::armarx::FloatVariantData)" docType="Map(float)" optional="no">
			<Description>The waving joint back in</Description>
			<DefaultValue profile="YouBotSimulation" value='{"map":{"arm_joint_4":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-0.8}}},"type":"::armarx::StringValueMapBase"}' docValue="arm_joint_4: -0.8\n"/>
			<DefaultValue profile="ArmarSimulation" value='{"map":{"Elbow L":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-1.5}}},"type":"::armarx::StringValueMapBase"}' docValue="Elbow L: -1.5\n"/>
		</Parameter>
		<Parameter name="waveOut" type="::armarx::StringValueMapBase(::armarx::FloatVariantData)" docType="Map(float)" optional="no">
			<Description>The waving joint out</Description>
			<DefaultValue profile="YouBotSimulation" value='{"map":{"arm_joint_4":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.8}}},"type":"::armarx::StringValueMapBase"}' docValue="arm_joint_4: 0.8\n"/>
			<DefaultValue profile="ArmarSimulation" value='{"map":{"Elbow L":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-0.3}}},"type":"::armarx::StringValueMapBase"}' docValue="Elbow L: -0.3\n"/>
		</Parameter>
		<Parameter name="waves" type="::armarx::IntVariantData" docType="int" optional="no">
			<Description>How many times the arm waves</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":3}}' docValue="3"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="waved" type="::armarx::IntVariantData" docType="int" optional="no">
			<Description>How many times the arm waved</Description>
		</Parameter>
	</OutputParameters>
	<LocalParameters>
		<Parameter name="count" type="::armarx::IntVariantData" docType="int" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":0}}' docValue="0"/>
		</Parameter>
	</LocalParameters>
	<Substates>
		<RemoteState name="Count" refuuid="5CC0A17E-0000-4000-8000-000000000002" proxyName="SccUtilityRemoteStateOfferer" left="660" top="380" boundingSquareSize="120"/>
		<RemoteState name="FinalPose" refuuid="5C0B0001-0000-4000-8000-0000000000A1" proxyName="MotionControlGroupRemoteStateOfferer" left="900" top="380" boundingSquareSize="120"/>
		<RemoteState name="InitPose" refuuid="5C0B0001-0000-4000-8000-0000000000A1" proxyName="MotionControlGroupRemoteStateOfferer" left="100" top="200" boundingSquareSize="120"/>
		<EndState name="Success" event="Success" left="1080" top="380" boundingSquareSize="100"/>
		<RemoteState name="WaveIn" refuuid="5C0B0001-0000-4000-8000-0000000000A1" proxyName="MotionControlGroupRemoteStateOfferer" left="380" top="380" boundingSquareSize="120"/>
		<RemoteState name="WaveOut" refuuid="5C0B0001-0000-4000-8000-0000000000A1" proxyName="MotionControlGroupRemoteStateOfferer" left="380" top="200" boundingSquareSize="120"/>
	</Substates>
	<Events/>
	<StartState substateName="InitPose">
		<ParameterMappings>
			<ParameterMapping sourceType="Parent" from="initPose" to="jointTargets"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Count" to="FinalPose" eventName="MaxReached">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="finalPose" to="jointTargets"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="value" to="waved"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
		<Transition from="Count" to="WaveIn" eventName="Continue">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="waveIn" to="jointTargets"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal>
				<ParameterMapping sourceType="Output" from="value" to="count"/>
			</ParameterMappingsToParentsLocal>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="FinalPose" to="Success" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="InitPose" to="WaveOut" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="waveOut" to="jointTargets"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="WaveIn" to="WaveOut" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="waveOut" to="jointTargets"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="WaveOut" to="Count" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="waves" to="max"/>
				<ParameterMapping sourceType="Parent" from="count" to="value"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>

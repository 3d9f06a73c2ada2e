<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="PlaceObject" uuid="F1608000-0000-4000-8000-000000000001" width="1500" height="650" type="Normal State">
	<InputParameters>
		<Parameter name="approachOffset" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>TCP position relative to the object's centre before grasping (mm, global frame)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":0,"y":0,"z":120}}}' docValue="(0, 0, 120)"/>
			<DefaultValue profile="ICubSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":-15,"y":-10,"z":100}}}' docValue="(-15, -10, 100)"/>
		</Parameter>
		<Parameter name="carryOffset" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>TCP position relative to the centre of 'onto' while carrying the object there, and after releasing it (mm, global frame)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":0,"y":0,"z":150}}}' docValue="(0, 0, 150)"/>
			<DefaultValue profile="ICubSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":-15,"y":-14,"z":110}}}' docValue="(-15, -14, 110)"/>
		</Parameter>
		<Parameter name="chain" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The kinematic chain whose TCP moves (robot side file)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"HipLeftArm"}}' docValue="HipLeftArm"/>
			<DefaultValue profile="ICubSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"RightArm"}}' docValue="RightArm"/>
		</Parameter>
		<Parameter name="graspOffset" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>TCP position relative to the object's centre when grasping it (mm, global frame)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":0,"y":0,"z":20}}}' docValue="(0, 0, 20)"/>
			<DefaultValue profile="ICubSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":-15,"y":-10,"z":15}}}' docValue="(-15, -10, 15)"/>
		</Parameter>
		<Parameter name="hand" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The hand on that chain</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"LeftHand"}}' docValue="LeftHand"/>
			<DefaultValue profile="ICubSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"RightHand"}}' docValue="RightHand"/>
		</Parameter>
		<Parameter name="object" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The object to put down: its pose comes from ObjectMemory</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"cube"}}' docValue="cube"/>
		</Parameter>
		<Parameter name="onto" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>Where to put it: another object in ObjectMemory (e.g. a mat on the table)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"mat"}}' docValue="mat"/>
		</Parameter>
		<Parameter name="placeOffset" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>TCP position relative to the centre of 'onto' when the held object rests on it (mm, global frame; where the object sits in the hand differs per robot)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":0,"y":0,"z":50}}}' docValue="(0, 0, 50)"/>
			<DefaultValue profile="ICubSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":-15,"y":-14,"z":45}}}' docValue="(-15, -14, 45)"/>
		</Parameter>
		<Parameter name="readyPose" type="::armarx::StringValueMapBase(::armarx::FloatVariantData)" docType="Map(float)" optional="no">
			<Description>Joint angles from which the hand reaches the object (rad); the hand points forward</Description>
			<DefaultValue value='{"map":{"Hip Pitch":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.1}},"Shoulder 1 L":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-0.77}},"Elbow L":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-0.61}},"Wrist 2 L":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-0.29}}},"type":"::armarx::StringValueMapBase"}' docValue="Hip Pitch 0.1, Shoulder 1 L -0.77, Elbow L -0.61, Wrist 2 L -0.29"/>
			<DefaultValue profile="ICubSimulation" value='{"map":{"r_shoulder_pitch":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-0.388}},"r_elbow":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-1.645}},"r_wrist_pitch":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.462}}},"type":"::armarx::StringValueMapBase"}' docValue="r_shoulder_pitch -0.388, r_elbow -1.645, r_wrist_pitch 0.462"/>
		</Parameter>
		<Parameter name="timeoutMs" type="::armarx::IntVariantData" docType="int" optional="no">
			<Description>Failure when a motion (or the hand) is not done after this long (simulated time)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":10000}}' docValue="10000"/>
		</Parameter>
		<Parameter name="tolerance" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>How close the TCP must get to each position (mm)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":5.0}}' docValue="5.0"/>
		</Parameter>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates>
		<RemoteState name="Approach" refuuid="5C0B5E40-0000-4000-8000-000000000001" proxyName="VisualServoGroupRemoteStateOfferer" left="340" top="200" boundingSquareSize="120"/>
		<RemoteState name="Carry" refuuid="5C0B5E40-0000-4000-8000-000000000001" proxyName="VisualServoGroupRemoteStateOfferer" left="760" top="200" boundingSquareSize="120"/>
		<RemoteState name="Close" refuuid="5C0B0003-0000-4000-8000-0000000000A3" proxyName="HandGroupRemoteStateOfferer" left="620" top="200" boundingSquareSize="120"/>
		<EndState name="Failure" event="Failure" left="1400" top="450" boundingSquareSize="100"/>
		<RemoteState name="Grasp" refuuid="5C0B5E40-0000-4000-8000-000000000001" proxyName="VisualServoGroupRemoteStateOfferer" left="480" top="200" boundingSquareSize="120"/>
		<RemoteState name="Lower" refuuid="5C0B5E40-0000-4000-8000-000000000001" proxyName="VisualServoGroupRemoteStateOfferer" left="900" top="200" boundingSquareSize="120"/>
		<RemoteState name="Open" refuuid="5C0B0002-0000-4000-8000-0000000000A2" proxyName="HandGroupRemoteStateOfferer" left="200" top="200" boundingSquareSize="120"/>
		<RemoteState name="Ready" refuuid="5C0B0001-0000-4000-8000-0000000000A1" proxyName="MotionControlGroupRemoteStateOfferer" left="60" top="200" boundingSquareSize="120"/>
		<RemoteState name="Release" refuuid="5C0B0002-0000-4000-8000-0000000000A2" proxyName="HandGroupRemoteStateOfferer" left="1040" top="200" boundingSquareSize="120"/>
		<RemoteState name="Retreat" refuuid="5C0B5E40-0000-4000-8000-000000000001" proxyName="VisualServoGroupRemoteStateOfferer" left="1180" top="200" boundingSquareSize="120"/>
		<EndState name="Success" event="Success" left="1400" top="200" boundingSquareSize="100"/>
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
			<ParameterMapping sourceType="Parent" from="timeoutMs" to="timeoutMs"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Ready" to="Open" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="hand" to="hand"/>
				<ParameterMapping sourceType="Parent" from="timeoutMs" to="timeoutMs"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Open" to="Approach" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="chain" to="chain"/>
				<ParameterMapping sourceType="Parent" from="object" to="object"/>
				<ParameterMapping sourceType="Parent" from="approachOffset" to="offset"/>
				<ParameterMapping sourceType="Parent" from="tolerance" to="tolerance"/>
				<ParameterMapping sourceType="Parent" from="timeoutMs" to="timeoutMs"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Approach" to="Grasp" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="chain" to="chain"/>
				<ParameterMapping sourceType="Parent" from="object" to="object"/>
				<ParameterMapping sourceType="Parent" from="graspOffset" to="offset"/>
				<ParameterMapping sourceType="Parent" from="tolerance" to="tolerance"/>
				<ParameterMapping sourceType="Parent" from="timeoutMs" to="timeoutMs"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Grasp" to="Close" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="hand" to="hand"/>
				<ParameterMapping sourceType="Parent" from="timeoutMs" to="timeoutMs"/>
				<ParameterMapping sourceType="Value" from="" to="requireObject" value='true'/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Close" to="Carry" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="chain" to="chain"/>
				<ParameterMapping sourceType="Parent" from="onto" to="object"/>
				<ParameterMapping sourceType="Parent" from="carryOffset" to="offset"/>
				<ParameterMapping sourceType="Parent" from="tolerance" to="tolerance"/>
				<ParameterMapping sourceType="Parent" from="timeoutMs" to="timeoutMs"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Carry" to="Lower" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="chain" to="chain"/>
				<ParameterMapping sourceType="Parent" from="onto" to="object"/>
				<ParameterMapping sourceType="Parent" from="placeOffset" to="offset"/>
				<ParameterMapping sourceType="Parent" from="tolerance" to="tolerance"/>
				<ParameterMapping sourceType="Parent" from="timeoutMs" to="timeoutMs"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Lower" to="Release" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="hand" to="hand"/>
				<ParameterMapping sourceType="Parent" from="timeoutMs" to="timeoutMs"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Release" to="Retreat" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="chain" to="chain"/>
				<ParameterMapping sourceType="Parent" from="onto" to="object"/>
				<ParameterMapping sourceType="Parent" from="carryOffset" to="offset"/>
				<ParameterMapping sourceType="Parent" from="tolerance" to="tolerance"/>
				<ParameterMapping sourceType="Parent" from="timeoutMs" to="timeoutMs"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Retreat" to="Success" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Ready" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Open" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Approach" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Grasp" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Close" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Carry" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Lower" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Release" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Retreat" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
	</Transitions>
</State>


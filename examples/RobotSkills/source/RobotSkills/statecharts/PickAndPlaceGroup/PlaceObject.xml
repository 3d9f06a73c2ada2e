<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="PlaceObject" uuid="5C0B0102-0000-4000-8000-000000000102" width="1500" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="approach" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>Pre-grasp / pre-place TCP position relative to the grasp / place one (mm, global frame)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":0,"y":0,"z":100}}}' docValue="(0, 0, 100)"/>
		</Parameter>
		<Parameter name="chain" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The kinematic chain whose TCP moves (robot side file)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"HipLeftArm"}}' docValue="HipLeftArm"/>
			<DefaultValue profile="YouBotSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"Arm"}}' docValue="Arm"/>
			<DefaultValue profile="ICubSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"RightArm"}}' docValue="RightArm"/>
		</Parameter>
		<Parameter name="graspOffset" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>TCP position relative to the object's centre when grasped (mm, global frame)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":0,"y":0,"z":20}}}' docValue="(0, 0, 20)"/>
			<DefaultValue profile="YouBotSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":0,"y":0,"z":0}}}' docValue="(0, 0, 0)"/>
			<DefaultValue profile="ICubSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":-15,"y":-10,"z":19}}}' docValue="(-15, -10, 19)"/>
		</Parameter>
		<Parameter name="hand" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The hand on that chain</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"LeftHand"}}' docValue="LeftHand"/>
			<DefaultValue profile="YouBotSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"Gripper"}}' docValue="Gripper"/>
			<DefaultValue profile="ICubSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"RightHand"}}' docValue="RightHand"/>
		</Parameter>
		<Parameter name="orientation" type="::armarx::BoolVariantData" docType="bool" optional="no">
			<Description>Also control the TCP's orientation roll/pitch/yaw (false for arms with fewer than 6 joints)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::BoolVariantData","value":true}}' docValue="true"/>
			<DefaultValue profile="YouBotSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::BoolVariantData","value":false}}' docValue="false"/>
			<DefaultValue profile="ICubSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::BoolVariantData","value":false}}' docValue="false"/>
		</Parameter>
		<Parameter name="pitch" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>TCP orientation while grasping, global frame (rad); -1.5708: the hand points forward (side grasp)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-1.5708}}' docValue="-1.5708"/>
			<DefaultValue profile="YouBotSimulation" value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}' docValue="0.0"/>
		</Parameter>
		<Parameter name="place" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>Where the held object's centre goes (mm, global frame)</Description>
		</Parameter>
		<Parameter name="roll" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>TCP orientation while grasping, global frame (rad)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}' docValue="0.0"/>
		</Parameter>
		<Parameter name="timeoutMs" type="::armarx::IntVariantData" docType="int" optional="no">
			<Description>Failure when a motion (or the hand) is not done after this long (simulated time)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":10000}}' docValue="10000"/>
		</Parameter>
		<Parameter name="tolerance" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>How close the TCP must get to each pose (mm)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":5.0}}' docValue="5.0"/>
		</Parameter>
		<Parameter name="yaw" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>TCP orientation while grasping, global frame (rad)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}' docValue="0.0"/>
		</Parameter>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters>
		<Parameter name="atX" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>A TCP waypoint (mm, global)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}' docValue="0.0"/>
		</Parameter>
		<Parameter name="atY" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>A TCP waypoint (mm, global)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}' docValue="0.0"/>
		</Parameter>
		<Parameter name="atZ" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>A TCP waypoint (mm, global)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}' docValue="0.0"/>
		</Parameter>
		<Parameter name="preX" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>A TCP waypoint (mm, global)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}' docValue="0.0"/>
		</Parameter>
		<Parameter name="preY" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>A TCP waypoint (mm, global)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}' docValue="0.0"/>
		</Parameter>
		<Parameter name="preZ" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>A TCP waypoint (mm, global)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}' docValue="0.0"/>
		</Parameter>
	</LocalParameters>
	<Substates>
		<LocalState name="Waypoints" refuuid="5C0B0103-0000-4000-8000-000000000103" left="100" top="200" boundingSquareSize="120"/>
		<RemoteState name="PrePlace" refuuid="5C0B0008-0000-4000-8000-0000000000A8" proxyName="TCPControlGroupRemoteStateOfferer" left="300" top="200" boundingSquareSize="120"/>
		<RemoteState name="Lower" refuuid="5C0B0008-0000-4000-8000-0000000000A8" proxyName="TCPControlGroupRemoteStateOfferer" left="500" top="200" boundingSquareSize="120"/>
		<RemoteState name="Release" refuuid="5C0B0002-0000-4000-8000-0000000000A2" proxyName="HandGroupRemoteStateOfferer" left="700" top="200" boundingSquareSize="120"/>
		<RemoteState name="Retreat" refuuid="5C0B0008-0000-4000-8000-0000000000A8" proxyName="TCPControlGroupRemoteStateOfferer" left="900" top="200" boundingSquareSize="120"/>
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
	<StartState substateName="Waypoints">
		<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="approach" to="approach"/>
				<ParameterMapping sourceType="Parent" from="graspOffset" to="offset"/>
				<ParameterMapping sourceType="Parent" from="place" to="position"/>
		</ParameterMappings>
	</StartState>
	<Transitions>
		<Transition from="Waypoints" to="PrePlace" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="chain" to="chain"/>
				<ParameterMapping sourceType="Parent" from="orientation" to="orientation"/>
				<ParameterMapping sourceType="Parent" from="roll" to="roll"/>
				<ParameterMapping sourceType="Parent" from="pitch" to="pitch"/>
				<ParameterMapping sourceType="Parent" from="yaw" to="yaw"/>
				<ParameterMapping sourceType="Parent" from="tolerance" to="tolerance"/>
				<ParameterMapping sourceType="Parent" from="timeoutMs" to="timeoutMs"/>
				<ParameterMapping sourceType="Parent" from="preX" to="x"/>
				<ParameterMapping sourceType="Parent" from="preY" to="y"/>
				<ParameterMapping sourceType="Parent" from="preZ" to="z"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal>
				<ParameterMapping sourceType="Output" from="preX" to="preX"/>
				<ParameterMapping sourceType="Output" from="preY" to="preY"/>
				<ParameterMapping sourceType="Output" from="preZ" to="preZ"/>
				<ParameterMapping sourceType="Output" from="atX" to="atX"/>
				<ParameterMapping sourceType="Output" from="atY" to="atY"/>
				<ParameterMapping sourceType="Output" from="atZ" to="atZ"/>
			</ParameterMappingsToParentsLocal>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="PrePlace" to="Lower" eventName="Success">
			<ParameterMappings>
				<ParameterMapping sourceType="Parent" from="chain" to="chain"/>
				<ParameterMapping sourceType="Parent" from="orientation" to="orientation"/>
				<ParameterMapping sourceType="Parent" from="roll" to="roll"/>
				<ParameterMapping sourceType="Parent" from="pitch" to="pitch"/>
				<ParameterMapping sourceType="Parent" from="yaw" to="yaw"/>
				<ParameterMapping sourceType="Parent" from="tolerance" to="tolerance"/>
				<ParameterMapping sourceType="Parent" from="timeoutMs" to="timeoutMs"/>
				<ParameterMapping sourceType="Parent" from="atX" to="x"/>
				<ParameterMapping sourceType="Parent" from="atY" to="y"/>
				<ParameterMapping sourceType="Parent" from="atZ" to="z"/>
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
				<ParameterMapping sourceType="Parent" from="orientation" to="orientation"/>
				<ParameterMapping sourceType="Parent" from="roll" to="roll"/>
				<ParameterMapping sourceType="Parent" from="pitch" to="pitch"/>
				<ParameterMapping sourceType="Parent" from="yaw" to="yaw"/>
				<ParameterMapping sourceType="Parent" from="tolerance" to="tolerance"/>
				<ParameterMapping sourceType="Parent" from="timeoutMs" to="timeoutMs"/>
				<ParameterMapping sourceType="Parent" from="preX" to="x"/>
				<ParameterMapping sourceType="Parent" from="preY" to="y"/>
				<ParameterMapping sourceType="Parent" from="preZ" to="z"/>
			</ParameterMappings>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Retreat" to="Success" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="Waypoints" to="Failure" eventName="Failure">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput/>
		</Transition>
		<Transition from="PrePlace" to="Failure" eventName="Failure">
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

<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="VisualServo" uuid="5C0B5E40-0000-4000-8000-000000000001" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="chain" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The kinematic chain whose TCP moves</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"RightArm"}}' docValue="RightArm"/>
		</Parameter>
		<Parameter name="gain" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>TCP velocity per mm of distance to the target (1/s)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":3.0}}' docValue="3.0"/>
		</Parameter>
		<Parameter name="maxSpeed" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>Largest TCP speed commanded (mm/s)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":120.0}}' docValue="120.0"/>
		</Parameter>
		<Parameter name="object" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The object of ObjectMemory to servo to</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"cube"}}' docValue="cube"/>
		</Parameter>
		<Parameter name="offset" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>The target is the object's position plus this (global, mm): a grasp pose relative to the object</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":0.0,"y":0.0,"z":0.0}}}' docValue="0 0 0"/>
		</Parameter>
		<Parameter name="timeoutMs" type="::armarx::IntVariantData" docType="int" optional="no">
			<Description>Failure when the TCP is not there after this long (simulated time on the simulator)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":10000}}' docValue="10000"/>
		</Parameter>
		<Parameter name="tolerance" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>Success once the TCP is this close to the target (mm)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":5.0}}' docValue="5.0"/>
		</Parameter>
	</InputParameters>
	<OutputParameters>
		<Parameter name="target" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>The last target: the object's position then plus the offset (global, mm)</Description>
		</Parameter>
		<Parameter name="tcpPosition" type="::armarx::Vector3Base" docType="Vector3" optional="no">
			<Description>Where the TCP is when the state is left (global, mm)</Description>
		</Parameter>
	</OutputParameters>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Success">
			<Description>The skill did what it was asked</Description>
		</Event>
		<Event name="Failure">
			<Description>It could not (the event's reason says why)</Description>
		</Event>
	</Events>
	<Transitions/>
</State>


<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="MoveTCP" uuid="5C0B0008-0000-4000-8000-0000000000A8" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="chain" type="::armarx::StringVariantData" docType="string" optional="no">
			<Description>The kinematic chain whose TCP moves, as named in the robot's side file</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"Arm"}}' docValue="Arm"/>
		</Parameter>
		<Parameter name="x" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>Target TCP position, global frame (mm)</Description>
		</Parameter>
		<Parameter name="y" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>Target TCP position, global frame (mm)</Description>
		</Parameter>
		<Parameter name="z" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>Target TCP position, global frame (mm)</Description>
		</Parameter>
		<Parameter name="orientation" type="::armarx::BoolVariantData" docType="bool" optional="no">
			<Description>Also reach the orientation roll/pitch/yaw (false: position only)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::BoolVariantData","value":false}}' docValue="false"/>
		</Parameter>
		<Parameter name="roll" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>Target TCP orientation, global frame (rad; with orientation)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}' docValue="0.0"/>
		</Parameter>
		<Parameter name="pitch" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>Target TCP orientation, global frame (rad; with orientation)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}' docValue="0.0"/>
		</Parameter>
		<Parameter name="yaw" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>Target TCP orientation, global frame (rad; with orientation)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.0}}' docValue="0.0"/>
		</Parameter>
		<Parameter name="tolerance" type="::armarx::FloatVariantData" docType="float" optional="no">
			<Description>How close the TCP must get (mm; and tolerance/100 rad with orientation)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":5.0}}' docValue="5.0"/>
		</Parameter>
		<Parameter name="timeoutMs" type="::armarx::IntVariantData" docType="int" optional="no">
			<Description>Failure when the TCP is not there after this long (simulated time on the simulator)</Description>
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":10000}}' docValue="10000"/>
		</Parameter>
	</InputParameters>
	<OutputParameters/>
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

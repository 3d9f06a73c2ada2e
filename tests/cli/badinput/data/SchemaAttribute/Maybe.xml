<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Maybe" uuid="BAD1A2B3-0000-4000-8000-000000000041" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="speed" type="::armarx::FloatVariantData" docType="float" optional="maybe"/>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates/>
	<Events/>
	<Transitions/>
</State>

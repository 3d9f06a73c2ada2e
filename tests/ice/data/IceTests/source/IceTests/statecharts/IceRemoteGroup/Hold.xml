<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Hold" uuid="1CE00000-0000-4000-8000-000000000002" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="marker" type="::armarx::StringVariantData" docType="string" optional="no"/>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates/>
	<Events/>
	<Transitions/>
</State>

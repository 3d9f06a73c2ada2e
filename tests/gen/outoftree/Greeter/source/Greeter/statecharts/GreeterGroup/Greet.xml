<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Greet" uuid="030BCC8E-7310-413D-A51D-27793DD6294B" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="name" type="::armarx::StringVariantData" docType="string" optional="no"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="greeting" type="::armarx::StringVariantData" docType="string" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Done"/>
	</Events>
	<Transitions/>
</State>


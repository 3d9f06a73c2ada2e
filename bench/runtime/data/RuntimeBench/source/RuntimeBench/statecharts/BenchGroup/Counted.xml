<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Counted" uuid="DCA26C68-24FB-49A3-B57C-865AD1517E74" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="n" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</InputParameters>
	<OutputParameters/>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Go"/>
		<Event name="Stop"/>
	</Events>
	<Transitions/>
</State>


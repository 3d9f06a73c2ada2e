<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Doubler" uuid="3DCDBF8C-B6EF-4A19-B276-80F0E5516FCD" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="n" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="doubled" type="::armarx::IntVariantData" docType="int" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Done"/>
	</Events>
	<Transitions/>
</State>


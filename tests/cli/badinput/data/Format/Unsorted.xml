<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Unsorted" uuid="BAD1A2B3-0000-4000-8000-000000000021" width="800" height="600" type="Normal State">
    <InputParameters>
        <Parameter name="speed" type="::armarx::FloatVariantData" docType="float" optional="no"/>
        <Parameter name="count" type="::armarx::IntVariantData" docType="int" optional="no"/>
    </InputParameters>
    <OutputParameters></OutputParameters>
    <LocalParameters/>
    <Substates/>
    <Events/>
    <Transitions/>
</State>

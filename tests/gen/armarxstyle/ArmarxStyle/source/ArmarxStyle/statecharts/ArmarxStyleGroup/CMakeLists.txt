# A group whose user code is written the ArmarX way (emitSuccess(), emitFailure(),
# createEventEmpty()), built like any user's group; tests/cli/generate/armarx-style-*.test run it.
scc_add_statechart_group(ArmarxStyleGroupPlugin GROUP ArmarxStyleGroup.scgxml)
scc_warnings(ArmarxStyleGroupPlugin)

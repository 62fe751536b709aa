"""CRCL stage: NIST's command vocabulary, the command templates of actions, and CRCL XML output.

``schema`` reads the command set from the packaged CRCLCommands.xsd; ``vocabulary`` maps kdsl
argument names onto its elements; ``template`` turns an action's robot commands into command
templates (the rows of the command tables); ``program`` instantiates them into CRCL XML.
"""

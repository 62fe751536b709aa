<?xml version="1.0" encoding="UTF-8"?>
<CRCLProgram xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="CRCLProgramInstance.xsd">
  <InitCanon>
    <Name>pick-and-place</Name>
    <CommandID>1</CommandID>
  </InitCanon>
  <MiddleCommand xsi:type="MessageType">
    <CommandID>2</CommandID>
    <Message>pick part_1 with gripper_1</Message>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetLengthUnitsType">
    <CommandID>3</CommandID>
    <UnitName>meter</UnitName>
  </MiddleCommand>
  <MiddleCommand xsi:type="EnableGripperType">
    <CommandID>4</CommandID>
    <GripperName>gripper_1</GripperName>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetEndEffectorType">
    <CommandID>5</CommandID>
    <Setting>1</Setting>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>6</CommandID>
    <MoveStraight>false</MoveStraight>
    <EndPosition>
      <Point>
        <X>0.5</X>
        <Y>0.25</Y>
        <Z>0.3</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>-1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetTransSpeedType">
    <CommandID>7</CommandID>
    <TransSpeed xsi:type="TransSpeedRelativeType">
      <Fraction>0.25</Fraction>
    </TransSpeed>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>8</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>0.5</X>
        <Y>0.25</Y>
        <Z>0.1</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>-1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetEndEffectorType">
    <CommandID>9</CommandID>
    <Setting>0</Setting>
  </MiddleCommand>
  <MiddleCommand xsi:type="DwellType">
    <CommandID>10</CommandID>
    <DwellTime>0.1</DwellTime>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>11</CommandID>
    <MoveStraight>true</MoveStraight>
    <EndPosition>
      <Point>
        <X>0.5</X>
        <Y>0.25</Y>
        <Z>0.3</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>-1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetTransSpeedType">
    <CommandID>12</CommandID>
    <TransSpeed xsi:type="TransSpeedAbsoluteType">
      <Setting>0.5</Setting>
    </TransSpeed>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveThroughToType">
    <CommandID>13</CommandID>
    <MoveStraight>false</MoveStraight>
    <Waypoint>
      <Point>
        <X>-0.3</X>
        <Y>0.4</Y>
        <Z>0.42</Z>
      </Point>
      <XAxis>
        <I>1</I>
        <J>0</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>-1</K>
      </ZAxis>
    </Waypoint>
    <Waypoint>
      <Point>
        <X>-0.35</X>
        <Y>0.45</Y>
        <Z>0.23</Z>
      </Point>
      <XAxis>
        <I>0</I>
        <J>1</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>-1</K>
      </ZAxis>
    </Waypoint>
    <Waypoint>
      <Point>
        <X>-0.35</X>
        <Y>0.45</Y>
        <Z>0.13</Z>
      </Point>
      <XAxis>
        <I>0</I>
        <J>1</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>-1</K>
      </ZAxis>
    </Waypoint>
    <NumPositions>3</NumPositions>
  </MiddleCommand>
  <MiddleCommand xsi:type="SetEndEffectorType">
    <CommandID>14</CommandID>
    <Setting>1</Setting>
  </MiddleCommand>
  <MiddleCommand xsi:type="StopMotionType">
    <CommandID>15</CommandID>
    <StopCondition>Normal</StopCondition>
  </MiddleCommand>
  <MiddleCommand xsi:type="MoveToType">
    <CommandID>16</CommandID>
    <MoveStraight>false</MoveStraight>
    <EndPosition>
      <Point>
        <X>-0.35</X>
        <Y>0.45</Y>
        <Z>0.43</Z>
      </Point>
      <XAxis>
        <I>0</I>
        <J>1</J>
        <K>0</K>
      </XAxis>
      <ZAxis>
        <I>0</I>
        <J>0</J>
        <K>-1</K>
      </ZAxis>
    </EndPosition>
  </MiddleCommand>
  <EndCanon>
    <CommandID>17</CommandID>
  </EndCanon>
</CRCLProgram>

<?xml version="1.0" encoding="UTF-8"?>

<!-- World of scenario demo: A cell with a tray written nested and a part written flat. -->

<Cell
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:noNamespaceSchemaLocation="../xsd/cell.xsd">
  <Name>cell_1</Name>
  <At xsi:type="PoseType">
    <Name>cell_pose</Name>
    <RefObject>cell_1</RefObject>
    <X>0</X>
    <Y>0</Y>
  </At>
  <Tray>
    <Name>tray_1</Name>
    <At xsi:type="PoseType">
      <Name>tray_pose</Name>
      <RefObject>cell_1</RefObject>
      <X>1.5</X>
      <Y>-0.25</Y>
    </At>
    <Part>
      <Name>part_1</Name>
      <At xsi:type="PoseType">
        <Name>part_1_pose</Name>
        <RefObject>tray_1</RefObject>
        <X>0.1</X>
        <Y>0</Y>
        <Stamp>2013-07-24T12:00:00</Stamp>
      </At>
      <Colour>red</Colour>
      <Weight>0.2</Weight>
      <Serial>p1</Serial>
    </Part>
    <Fill>50</Fill>
  </Tray>
  <Object xsi:type="PartType">
    <Name>part_2</Name>
    <At xsi:type="PoseType">
      <Name>part_2_pose</Name>
      <RefObject>cell_1</RefObject>
      <X>2</X>
      <Y>2</Y>
    </At>
    <Label>Loose &amp; &lt;unsorted&gt; "part"&#10;second line</Label>
    <Colour>blue</Colour>
    <Weight>1</Weight>
    <Serial>p2</Serial>
  </Object>
  <Count>2</Count>
  <Tags>part_1</Tags>
  <Tags>part_2</Tags>
  <Ok>true</Ok>
</Cell>

<?xml version="1.0" encoding="utf-8"?>
<annotations>
  <version>1.1</version>
  <meta>
    <task>
      <id>1</id>
      <name>sample</name>
      <size>500</size>
      <mode>interpolation</mode>
      <overlap>0</overlap>
      <bugtracker></bugtracker>
      <created>1970-01-01 00:00:00.000000+00:00</created>
      <updated>1970-01-01 00:00:00.000000+00:00</updated>
      <subset>default</subset>
      <start_frame>0</start_frame>
      <stop_frame>499</stop_frame>
      <frame_filter></frame_filter>
      <segments>
        <segment>
          <id>1</id>
          <start>0</start>
          <stop>499</stop>
          <url></url>
        </segment>
      </segments>
      <owner></owner>
      <assignee></assignee>
      <labels>
        <label>
          <name>body</name>
          <color>#3d9df3</color>
          <type>rectangle</type>
          <attributes>
            <attribute>
              <name>person_id</name>
              <mutable>False</mutable>
              <input_type>number</input_type>
              <default_value>0</default_value>
              <values>0
4294967295
1</values>
            </attribute>
          </attributes>
        </label>
        <label>
          <name>face</name>
          <color>#f3a53d</color>
          <type>rectangle</type>
          <attributes>
            <attribute>
              <name>person_id</name>
              <mutable>False</mutable>
              <input_type>number</input_type>
              <default_value>0</default_value>
              <values>0
4294967295
1</values>
            </attribute>
          </attributes>
        </label>
      </labels>
      <original_size>
        <width>640</width>
        <height>480</height>
      </original_size>
    </task>
    <dumped>1970-01-01 00:00:00.000000+00:00</dumped>
  </meta>
  <track id="0" label="body" source="manual" group_id="1">
    <box frame="0" keyframe="1" outside="0" occluded="0" xtl="42.40" ytl="105.36" xbr="302.88" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="1" keyframe="1" outside="0" occluded="0" xtl="42.85" ytl="105.36" xbr="303.33" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="2" keyframe="1" outside="0" occluded="0" xtl="43.30" ytl="105.36" xbr="303.78" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="3" keyframe="1" outside="0" occluded="0" xtl="43.74" ytl="105.36" xbr="304.22" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="4" keyframe="1" outside="0" occluded="0" xtl="44.17" ytl="105.36" xbr="304.65" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="5" keyframe="1" outside="0" occluded="0" xtl="44.60" ytl="105.36" xbr="305.08" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="6" keyframe="1" outside="0" occluded="0" xtl="45.02" ytl="105.36" xbr="305.50" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="7" keyframe="1" outside="0" occluded="0" xtl="45.43" ytl="105.36" xbr="305.91" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="8" keyframe="1" outside="0" occluded="0" xtl="45.82" ytl="105.36" xbr="306.30" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="9" keyframe="1" outside="0" occluded="0" xtl="46.20" ytl="105.36" xbr="306.68" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="10" keyframe="1" outside="0" occluded="0" xtl="46.56" ytl="105.36" xbr="307.04" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="11" keyframe="1" outside="0" occluded="0" xtl="46.90" ytl="105.36" xbr="307.38" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="12" keyframe="1" outside="0" occluded="0" xtl="47.22" ytl="105.36" xbr="307.70" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="13" keyframe="1" outside="0" occluded="0" xtl="47.52" ytl="105.36" xbr="308.00" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="14" keyframe="1" outside="0" occluded="0" xtl="47.80" ytl="105.36" xbr="308.28" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="15" keyframe="1" outside="0" occluded="0" xtl="48.05" ytl="105.36" xbr="308.53" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="16" keyframe="1" outside="0" occluded="0" xtl="48.27" ytl="105.36" xbr="308.75" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="17" keyframe="1" outside="0" occluded="0" xtl="48.47" ytl="105.36" xbr="308.95" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="18" keyframe="1" outside="0" occluded="0" xtl="48.65" ytl="105.36" xbr="309.13" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="19" keyframe="1" outside="0" occluded="0" xtl="48.79" ytl="105.36" xbr="309.27" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="20" keyframe="1" outside="0" occluded="0" xtl="48.91" ytl="105.36" xbr="309.39" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="21" keyframe="1" outside="0" occluded="0" xtl="49.00" ytl="105.36" xbr="309.48" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="22" keyframe="1" outside="0" occluded="0" xtl="49.06" ytl="105.36" xbr="309.54" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="23" keyframe="1" outside="0" occluded="0" xtl="49.09" ytl="105.36" xbr="309.57" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="24" keyframe="1" outside="0" occluded="0" xtl="49.09" ytl="105.36" xbr="309.57" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="25" keyframe="1" outside="0" occluded="0" xtl="49.06" ytl="105.36" xbr="309.54" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="26" keyframe="1" outside="0" occluded="0" xtl="49.00" ytl="105.36" xbr="309.48" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="27" keyframe="1" outside="0" occluded="0" xtl="48.92" ytl="105.36" xbr="309.40" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="28" keyframe="1" outside="0" occluded="0" xtl="48.80" ytl="105.36" xbr="309.28" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="29" keyframe="1" outside="0" occluded="0" xtl="48.66" ytl="105.36" xbr="309.14" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="30" keyframe="1" outside="0" occluded="0" xtl="48.50" ytl="105.36" xbr="308.98" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="31" keyframe="1" outside="0" occluded="0" xtl="48.31" ytl="105.36" xbr="308.79" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="32" keyframe="1" outside="0" occluded="0" xtl="48.09" ytl="105.36" xbr="308.57" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="33" keyframe="1" outside="0" occluded="0" xtl="47.85" ytl="105.36" xbr="308.33" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="34" keyframe="1" outside="0" occluded="0" xtl="47.59" ytl="105.36" xbr="308.07" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="35" keyframe="1" outside="0" occluded="0" xtl="47.31" ytl="105.36" xbr="307.79" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="36" keyframe="1" outside="0" occluded="0" xtl="47.01" ytl="105.36" xbr="307.49" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="37" keyframe="1" outside="0" occluded="0" xtl="46.69" ytl="105.36" xbr="307.17" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="38" keyframe="1" outside="0" occluded="0" xtl="46.36" ytl="105.36" xbr="306.84" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="39" keyframe="1" outside="0" occluded="0" xtl="46.01" ytl="105.36" xbr="306.49" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="40" keyframe="1" outside="0" occluded="0" xtl="45.65" ytl="105.36" xbr="306.13" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="41" keyframe="1" outside="0" occluded="0" xtl="45.29" ytl="105.36" xbr="305.77" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="42" keyframe="1" outside="0" occluded="0" xtl="44.91" ytl="105.36" xbr="305.39" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="43" keyframe="1" outside="0" occluded="0" xtl="44.53" ytl="105.36" xbr="305.01" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="44" keyframe="1" outside="0" occluded="0" xtl="44.14" ytl="105.36" xbr="304.62" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="45" keyframe="1" outside="0" occluded="0" xtl="43.75" ytl="105.36" xbr="304.23" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="46" keyframe="1" outside="0" occluded="0" xtl="43.36" ytl="105.36" xbr="303.84" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="47" keyframe="1" outside="0" occluded="0" xtl="42.98" ytl="105.36" xbr="303.46" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="48" keyframe="1" outside="0" occluded="0" xtl="42.60" ytl="105.36" xbr="303.08" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="49" keyframe="1" outside="0" occluded="0" xtl="42.22" ytl="105.36" xbr="302.70" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="50" keyframe="1" outside="0" occluded="0" xtl="41.85" ytl="105.36" xbr="302.33" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="51" keyframe="1" outside="0" occluded="0" xtl="41.49" ytl="105.36" xbr="301.97" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="52" keyframe="1" outside="0" occluded="0" xtl="41.15" ytl="105.36" xbr="301.63" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="53" keyframe="1" outside="0" occluded="0" xtl="40.81" ytl="105.36" xbr="301.29" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="54" keyframe="1" outside="0" occluded="0" xtl="40.50" ytl="105.36" xbr="300.98" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="55" keyframe="1" outside="0" occluded="0" xtl="40.20" ytl="105.36" xbr="300.68" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="56" keyframe="1" outside="0" occluded="0" xtl="39.92" ytl="105.36" xbr="300.40" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="57" keyframe="1" outside="0" occluded="0" xtl="39.65" ytl="105.36" xbr="300.13" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="58" keyframe="1" outside="0" occluded="0" xtl="39.42" ytl="105.36" xbr="299.90" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="59" keyframe="1" outside="0" occluded="0" xtl="39.20" ytl="105.36" xbr="299.68" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="60" keyframe="1" outside="0" occluded="0" xtl="39.01" ytl="105.36" xbr="299.49" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="61" keyframe="1" outside="0" occluded="0" xtl="38.84" ytl="105.36" xbr="299.32" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="62" keyframe="1" outside="0" occluded="0" xtl="38.70" ytl="105.36" xbr="299.18" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="63" keyframe="1" outside="0" occluded="0" xtl="38.59" ytl="105.36" xbr="299.07" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="64" keyframe="1" outside="0" occluded="0" xtl="38.50" ytl="105.36" xbr="298.98" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="65" keyframe="1" outside="0" occluded="0" xtl="38.45" ytl="105.36" xbr="298.93" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="66" keyframe="1" outside="0" occluded="0" xtl="38.42" ytl="105.36" xbr="298.90" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="67" keyframe="1" outside="0" occluded="0" xtl="38.42" ytl="105.36" xbr="298.90" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="68" keyframe="1" outside="0" occluded="0" xtl="38.45" ytl="105.36" xbr="298.93" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="69" keyframe="1" outside="0" occluded="0" xtl="38.51" ytl="105.36" xbr="298.99" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="70" keyframe="1" outside="0" occluded="0" xtl="38.60" ytl="105.36" xbr="299.08" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="71" keyframe="1" outside="0" occluded="0" xtl="38.71" ytl="105.36" xbr="299.19" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="72" keyframe="1" outside="0" occluded="0" xtl="38.86" ytl="105.36" xbr="299.34" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="73" keyframe="1" outside="0" occluded="0" xtl="39.03" ytl="105.36" xbr="299.51" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="74" keyframe="1" outside="0" occluded="0" xtl="39.23" ytl="105.36" xbr="299.71" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="75" keyframe="1" outside="0" occluded="0" xtl="39.46" ytl="105.36" xbr="299.94" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="76" keyframe="1" outside="0" occluded="0" xtl="39.71" ytl="105.36" xbr="300.19" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="77" keyframe="1" outside="0" occluded="0" xtl="39.99" ytl="105.36" xbr="300.47" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="78" keyframe="1" outside="0" occluded="0" xtl="40.29" ytl="105.36" xbr="300.77" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="79" keyframe="1" outside="0" occluded="0" xtl="40.61" ytl="105.36" xbr="301.09" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="80" keyframe="1" outside="0" occluded="0" xtl="40.95" ytl="105.36" xbr="301.43" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="81" keyframe="1" outside="0" occluded="0" xtl="41.31" ytl="105.36" xbr="301.79" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="82" keyframe="1" outside="0" occluded="0" xtl="41.69" ytl="105.36" xbr="302.17" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="83" keyframe="1" outside="0" occluded="0" xtl="42.08" ytl="105.36" xbr="302.56" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="84" keyframe="1" outside="0" occluded="0" xtl="42.48" ytl="105.36" xbr="302.96" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="85" keyframe="1" outside="0" occluded="0" xtl="42.90" ytl="105.36" xbr="303.38" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="86" keyframe="1" outside="0" occluded="0" xtl="43.33" ytl="105.36" xbr="303.81" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="87" keyframe="1" outside="0" occluded="0" xtl="43.77" ytl="105.36" xbr="304.25" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="88" keyframe="1" outside="0" occluded="0" xtl="44.21" ytl="105.36" xbr="304.69" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="89" keyframe="1" outside="0" occluded="0" xtl="44.66" ytl="105.36" xbr="305.14" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="90" keyframe="1" outside="0" occluded="0" xtl="45.11" ytl="105.36" xbr="305.59" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="91" keyframe="1" outside="0" occluded="0" xtl="45.55" ytl="105.36" xbr="306.03" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="92" keyframe="1" outside="0" occluded="0" xtl="46.00" ytl="105.36" xbr="306.48" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="93" keyframe="1" outside="0" occluded="0" xtl="46.44" ytl="105.36" xbr="306.92" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="94" keyframe="1" outside="0" occluded="0" xtl="46.88" ytl="105.36" xbr="307.36" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="95" keyframe="1" outside="0" occluded="0" xtl="47.31" ytl="105.36" xbr="307.79" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="96" keyframe="1" outside="0" occluded="0" xtl="47.73" ytl="105.36" xbr="308.21" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="97" keyframe="1" outside="0" occluded="0" xtl="48.13" ytl="105.36" xbr="308.61" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="98" keyframe="1" outside="0" occluded="0" xtl="48.53" ytl="105.36" xbr="309.01" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="99" keyframe="1" outside="0" occluded="0" xtl="48.90" ytl="105.36" xbr="309.38" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="100" keyframe="1" outside="0" occluded="0" xtl="49.26" ytl="105.36" xbr="309.74" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="101" keyframe="1" outside="0" occluded="0" xtl="49.60" ytl="105.36" xbr="310.08" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="102" keyframe="1" outside="0" occluded="0" xtl="49.93" ytl="105.36" xbr="310.41" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="103" keyframe="1" outside="0" occluded="0" xtl="50.22" ytl="105.36" xbr="310.70" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="104" keyframe="1" outside="0" occluded="0" xtl="50.50" ytl="105.36" xbr="310.98" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="105" keyframe="1" outside="0" occluded="0" xtl="50.75" ytl="105.36" xbr="311.23" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="106" keyframe="1" outside="0" occluded="0" xtl="50.98" ytl="105.36" xbr="311.46" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="107" keyframe="1" outside="0" occluded="0" xtl="51.18" ytl="105.36" xbr="311.66" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="108" keyframe="1" outside="0" occluded="0" xtl="51.35" ytl="105.36" xbr="311.83" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="109" keyframe="1" outside="0" occluded="0" xtl="51.50" ytl="105.36" xbr="311.98" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="110" keyframe="1" outside="0" occluded="0" xtl="51.62" ytl="105.36" xbr="312.10" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="111" keyframe="1" outside="0" occluded="0" xtl="51.70" ytl="105.36" xbr="312.18" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="112" keyframe="1" outside="0" occluded="0" xtl="51.76" ytl="105.36" xbr="312.24" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="113" keyframe="1" outside="0" occluded="0" xtl="51.79" ytl="105.36" xbr="312.27" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="114" keyframe="1" outside="0" occluded="0" xtl="51.79" ytl="105.36" xbr="312.27" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="115" keyframe="1" outside="0" occluded="0" xtl="51.77" ytl="105.36" xbr="312.25" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="116" keyframe="1" outside="0" occluded="0" xtl="51.71" ytl="105.36" xbr="312.19" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="117" keyframe="1" outside="0" occluded="0" xtl="51.62" ytl="105.36" xbr="312.10" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="118" keyframe="1" outside="0" occluded="0" xtl="51.51" ytl="105.36" xbr="311.99" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="119" keyframe="1" outside="0" occluded="0" xtl="51.37" ytl="105.36" xbr="311.85" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="120" keyframe="1" outside="0" occluded="0" xtl="51.20" ytl="105.36" xbr="311.68" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="121" keyframe="1" outside="0" occluded="0" xtl="51.01" ytl="105.36" xbr="311.49" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="122" keyframe="1" outside="0" occluded="0" xtl="50.80" ytl="105.36" xbr="311.28" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="123" keyframe="1" outside="0" occluded="0" xtl="50.56" ytl="105.36" xbr="311.04" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="124" keyframe="1" outside="0" occluded="0" xtl="50.30" ytl="105.36" xbr="310.78" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="125" keyframe="1" outside="0" occluded="0" xtl="50.01" ytl="105.36" xbr="310.49" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="126" keyframe="1" outside="0" occluded="0" xtl="49.71" ytl="105.36" xbr="310.19" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="127" keyframe="1" outside="0" occluded="0" xtl="49.40" ytl="105.36" xbr="309.88" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="128" keyframe="1" outside="0" occluded="0" xtl="49.06" ytl="105.36" xbr="309.54" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="129" keyframe="1" outside="0" occluded="0" xtl="48.72" ytl="105.36" xbr="309.20" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="130" keyframe="1" outside="0" occluded="0" xtl="48.36" ytl="105.36" xbr="308.84" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="131" keyframe="1" outside="0" occluded="0" xtl="47.99" ytl="105.36" xbr="308.47" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="132" keyframe="1" outside="0" occluded="0" xtl="47.62" ytl="105.36" xbr="308.10" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="133" keyframe="1" outside="0" occluded="0" xtl="47.23" ytl="105.36" xbr="307.71" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="134" keyframe="1" outside="0" occluded="0" xtl="46.85" ytl="105.36" xbr="307.33" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="135" keyframe="1" outside="0" occluded="0" xtl="46.46" ytl="105.36" xbr="306.94" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="136" keyframe="1" outside="0" occluded="0" xtl="46.07" ytl="105.36" xbr="306.55" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="137" keyframe="1" outside="0" occluded="0" xtl="45.68" ytl="105.36" xbr="306.16" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="138" keyframe="1" outside="0" occluded="0" xtl="45.30" ytl="105.36" xbr="305.78" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="139" keyframe="1" outside="0" occluded="0" xtl="44.92" ytl="105.36" xbr="305.40" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="140" keyframe="1" outside="0" occluded="0" xtl="44.56" ytl="105.36" xbr="305.04" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="141" keyframe="1" outside="0" occluded="0" xtl="44.20" ytl="105.36" xbr="304.68" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="142" keyframe="1" outside="0" occluded="0" xtl="43.85" ytl="105.36" xbr="304.33" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="143" keyframe="1" outside="0" occluded="0" xtl="43.52" ytl="105.36" xbr="304.00" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="144" keyframe="1" outside="0" occluded="0" xtl="43.20" ytl="105.36" xbr="303.68" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="145" keyframe="1" outside="0" occluded="0" xtl="42.90" ytl="105.36" xbr="303.38" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="146" keyframe="1" outside="0" occluded="0" xtl="42.62" ytl="105.36" xbr="303.10" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="147" keyframe="1" outside="0" occluded="0" xtl="42.36" ytl="105.36" xbr="302.84" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="148" keyframe="1" outside="0" occluded="0" xtl="42.12" ytl="105.36" xbr="302.60" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="149" keyframe="1" outside="0" occluded="0" xtl="41.90" ytl="105.36" xbr="302.38" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="150" keyframe="1" outside="0" occluded="0" xtl="41.71" ytl="105.36" xbr="302.19" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="151" keyframe="1" outside="0" occluded="0" xtl="41.55" ytl="105.36" xbr="302.03" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="152" keyframe="1" outside="0" occluded="0" xtl="41.41" ytl="105.36" xbr="301.89" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="153" keyframe="1" outside="0" occluded="0" xtl="41.29" ytl="105.36" xbr="301.77" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="154" keyframe="1" outside="0" occluded="0" xtl="41.21" ytl="105.36" xbr="301.69" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="155" keyframe="1" outside="0" occluded="0" xtl="41.15" ytl="105.36" xbr="301.63" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="156" keyframe="1" outside="0" occluded="0" xtl="41.12" ytl="105.36" xbr="301.60" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="157" keyframe="1" outside="0" occluded="0" xtl="41.12" ytl="105.36" xbr="301.60" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="158" keyframe="1" outside="0" occluded="0" xtl="41.15" ytl="105.36" xbr="301.63" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="159" keyframe="1" outside="0" occluded="0" xtl="41.21" ytl="105.36" xbr="301.69" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="160" keyframe="1" outside="0" occluded="0" xtl="41.30" ytl="105.36" xbr="301.78" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="161" keyframe="1" outside="0" occluded="0" xtl="41.42" ytl="105.36" xbr="301.90" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="162" keyframe="1" outside="0" occluded="0" xtl="41.56" ytl="105.36" xbr="302.04" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="163" keyframe="1" outside="0" occluded="0" xtl="41.74" ytl="105.36" xbr="302.22" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="164" keyframe="1" outside="0" occluded="0" xtl="41.94" ytl="105.36" xbr="302.42" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="165" keyframe="1" outside="0" occluded="0" xtl="42.16" ytl="105.36" xbr="302.64" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="166" keyframe="1" outside="0" occluded="0" xtl="42.42" ytl="105.36" xbr="302.90" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="167" keyframe="1" outside="0" occluded="0" xtl="42.69" ytl="105.36" xbr="303.17" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="168" keyframe="1" outside="0" occluded="0" xtl="42.99" ytl="105.36" xbr="303.47" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="169" keyframe="1" outside="0" occluded="0" xtl="43.31" ytl="105.36" xbr="303.79" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="170" keyframe="1" outside="0" occluded="0" xtl="43.65" ytl="105.36" xbr="304.13" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="171" keyframe="1" outside="0" occluded="1" xtl="44.01" ytl="105.36" xbr="304.49" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="172" keyframe="1" outside="0" occluded="1" xtl="44.39" ytl="105.36" xbr="304.87" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="173" keyframe="1" outside="0" occluded="1" xtl="44.78" ytl="105.36" xbr="305.26" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="174" keyframe="1" outside="0" occluded="1" xtl="45.19" ytl="105.36" xbr="305.67" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="175" keyframe="1" outside="0" occluded="1" xtl="45.61" ytl="105.36" xbr="306.09" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="176" keyframe="1" outside="0" occluded="1" xtl="46.04" ytl="105.36" xbr="306.52" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="177" keyframe="1" outside="0" occluded="1" xtl="46.47" ytl="105.36" xbr="306.95" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="178" keyframe="1" outside="0" occluded="1" xtl="46.92" ytl="105.36" xbr="307.40" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="179" keyframe="1" outside="0" occluded="1" xtl="47.36" ytl="105.36" xbr="307.84" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="180" keyframe="1" outside="0" occluded="1" xtl="47.81" ytl="105.36" xbr="308.29" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="181" keyframe="1" outside="0" occluded="1" xtl="48.26" ytl="105.36" xbr="308.74" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="182" keyframe="1" outside="0" occluded="1" xtl="48.71" ytl="105.36" xbr="309.19" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="183" keyframe="1" outside="0" occluded="1" xtl="49.15" ytl="105.36" xbr="309.63" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="184" keyframe="1" outside="0" occluded="1" xtl="49.58" ytl="105.36" xbr="310.06" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="185" keyframe="1" outside="0" occluded="1" xtl="50.01" ytl="105.36" xbr="310.49" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="186" keyframe="1" outside="0" occluded="1" xtl="50.43" ytl="105.36" xbr="310.91" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="187" keyframe="1" outside="0" occluded="1" xtl="50.84" ytl="105.36" xbr="311.32" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="188" keyframe="1" outside="0" occluded="1" xtl="51.23" ytl="105.36" xbr="311.71" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="189" keyframe="1" outside="0" occluded="1" xtl="51.61" ytl="105.36" xbr="312.09" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="190" keyframe="1" outside="0" occluded="1" xtl="51.97" ytl="105.36" xbr="312.45" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="191" keyframe="1" outside="0" occluded="1" xtl="52.31" ytl="105.36" xbr="312.79" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="192" keyframe="1" outside="0" occluded="1" xtl="52.63" ytl="105.36" xbr="313.11" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="193" keyframe="1" outside="0" occluded="1" xtl="52.93" ytl="105.36" xbr="313.41" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="194" keyframe="1" outside="0" occluded="1" xtl="53.21" ytl="105.36" xbr="313.69" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="195" keyframe="1" outside="0" occluded="1" xtl="53.46" ytl="105.36" xbr="313.94" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="196" keyframe="1" outside="0" occluded="1" xtl="53.68" ytl="105.36" xbr="314.16" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="197" keyframe="1" outside="0" occluded="1" xtl="53.88" ytl="105.36" xbr="314.36" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="198" keyframe="1" outside="0" occluded="1" xtl="54.06" ytl="105.36" xbr="314.54" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="199" keyframe="1" outside="0" occluded="1" xtl="54.20" ytl="105.36" xbr="314.68" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="200" keyframe="1" outside="0" occluded="1" xtl="54.32" ytl="105.36" xbr="314.80" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="201" keyframe="1" outside="0" occluded="1" xtl="54.41" ytl="105.36" xbr="314.89" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="202" keyframe="1" outside="0" occluded="1" xtl="54.47" ytl="105.36" xbr="314.95" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="203" keyframe="1" outside="0" occluded="1" xtl="54.50" ytl="105.36" xbr="314.98" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="204" keyframe="1" outside="0" occluded="1" xtl="54.50" ytl="105.36" xbr="314.98" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="205" keyframe="1" outside="0" occluded="1" xtl="54.47" ytl="105.36" xbr="314.95" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="206" keyframe="1" outside="0" occluded="1" xtl="54.41" ytl="105.36" xbr="314.89" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="207" keyframe="1" outside="0" occluded="1" xtl="54.33" ytl="105.36" xbr="314.81" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="208" keyframe="1" outside="0" occluded="1" xtl="54.22" ytl="105.36" xbr="314.70" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="209" keyframe="1" outside="0" occluded="1" xtl="54.08" ytl="105.36" xbr="314.56" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="210" keyframe="1" outside="0" occluded="1" xtl="53.91" ytl="105.36" xbr="314.39" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="211" keyframe="1" outside="0" occluded="1" xtl="53.72" ytl="105.36" xbr="314.20" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="212" keyframe="1" outside="0" occluded="1" xtl="53.50" ytl="105.36" xbr="313.98" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="213" keyframe="1" outside="0" occluded="1" xtl="53.26" ytl="105.36" xbr="313.74" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="214" keyframe="1" outside="0" occluded="1" xtl="53.00" ytl="105.36" xbr="313.48" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="215" keyframe="1" outside="0" occluded="1" xtl="52.72" ytl="105.36" xbr="313.20" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="216" keyframe="1" outside="0" occluded="1" xtl="52.42" ytl="105.36" xbr="312.90" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="217" keyframe="1" outside="0" occluded="1" xtl="52.10" ytl="105.36" xbr="312.58" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="218" keyframe="1" outside="0" occluded="1" xtl="51.77" ytl="105.36" xbr="312.25" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="219" keyframe="1" outside="0" occluded="1" xtl="51.42" ytl="105.36" xbr="311.90" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="220" keyframe="1" outside="0" occluded="1" xtl="51.07" ytl="105.36" xbr="311.55" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="221" keyframe="1" outside="0" occluded="1" xtl="50.70" ytl="105.36" xbr="311.18" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="222" keyframe="1" outside="0" occluded="1" xtl="50.32" ytl="105.36" xbr="310.80" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="223" keyframe="1" outside="0" occluded="1" xtl="49.94" ytl="105.36" xbr="310.42" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="224" keyframe="1" outside="0" occluded="1" xtl="49.55" ytl="105.36" xbr="310.03" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="225" keyframe="1" outside="0" occluded="1" xtl="49.16" ytl="105.36" xbr="309.64" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="226" keyframe="1" outside="0" occluded="1" xtl="48.78" ytl="105.36" xbr="309.26" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="227" keyframe="1" outside="0" occluded="1" xtl="48.39" ytl="105.36" xbr="308.87" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="228" keyframe="1" outside="0" occluded="1" xtl="48.01" ytl="105.36" xbr="308.49" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="229" keyframe="1" outside="0" occluded="1" xtl="47.63" ytl="105.36" xbr="308.11" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="230" keyframe="1" outside="0" occluded="0" xtl="47.26" ytl="105.36" xbr="307.74" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="231" keyframe="1" outside="0" occluded="0" xtl="46.90" ytl="105.36" xbr="307.38" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="232" keyframe="1" outside="0" occluded="0" xtl="46.56" ytl="105.36" xbr="307.04" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="233" keyframe="1" outside="0" occluded="0" xtl="46.22" ytl="105.36" xbr="306.70" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="234" keyframe="1" outside="0" occluded="0" xtl="45.91" ytl="105.36" xbr="306.39" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="235" keyframe="1" outside="0" occluded="0" xtl="45.61" ytl="105.36" xbr="306.09" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="236" keyframe="1" outside="0" occluded="0" xtl="45.33" ytl="105.36" xbr="305.81" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="237" keyframe="1" outside="0" occluded="0" xtl="45.07" ytl="105.36" xbr="305.55" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="238" keyframe="1" outside="0" occluded="0" xtl="44.83" ytl="105.36" xbr="305.31" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="239" keyframe="1" outside="0" occluded="0" xtl="44.61" ytl="105.36" xbr="305.09" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="240" keyframe="1" outside="0" occluded="0" xtl="44.42" ytl="105.36" xbr="304.90" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="241" keyframe="1" outside="0" occluded="0" xtl="44.25" ytl="105.36" xbr="304.73" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="242" keyframe="1" outside="0" occluded="0" xtl="44.11" ytl="105.36" xbr="304.59" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="243" keyframe="1" outside="0" occluded="0" xtl="44.00" ytl="105.36" xbr="304.48" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="244" keyframe="1" outside="0" occluded="0" xtl="43.91" ytl="105.36" xbr="304.39" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="245" keyframe="1" outside="0" occluded="0" xtl="43.86" ytl="105.36" xbr="304.34" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="246" keyframe="1" outside="0" occluded="0" xtl="43.83" ytl="105.36" xbr="304.31" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="247" keyframe="1" outside="0" occluded="0" xtl="43.83" ytl="105.36" xbr="304.31" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="248" keyframe="1" outside="0" occluded="0" xtl="43.86" ytl="105.36" xbr="304.34" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="249" keyframe="1" outside="0" occluded="0" xtl="43.92" ytl="105.36" xbr="304.40" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="250" keyframe="1" outside="0" occluded="0" xtl="44.01" ytl="105.36" xbr="304.49" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="251" keyframe="1" outside="0" occluded="0" xtl="44.12" ytl="105.36" xbr="304.60" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="252" keyframe="1" outside="0" occluded="0" xtl="44.27" ytl="105.36" xbr="304.75" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="253" keyframe="1" outside="0" occluded="0" xtl="44.44" ytl="105.36" xbr="304.92" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="254" keyframe="1" outside="0" occluded="0" xtl="44.64" ytl="105.36" xbr="305.12" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="255" keyframe="1" outside="0" occluded="0" xtl="44.87" ytl="105.36" xbr="305.35" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="256" keyframe="1" outside="0" occluded="0" xtl="45.12" ytl="105.36" xbr="305.60" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="257" keyframe="1" outside="0" occluded="0" xtl="45.40" ytl="105.36" xbr="305.88" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="258" keyframe="1" outside="0" occluded="0" xtl="45.70" ytl="105.36" xbr="306.18" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="259" keyframe="1" outside="0" occluded="0" xtl="46.02" ytl="105.36" xbr="306.50" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="260" keyframe="1" outside="0" occluded="0" xtl="46.36" ytl="105.36" xbr="306.84" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="261" keyframe="1" outside="0" occluded="0" xtl="46.72" ytl="105.36" xbr="307.20" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="262" keyframe="1" outside="0" occluded="0" xtl="47.10" ytl="105.36" xbr="307.58" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="263" keyframe="1" outside="0" occluded="0" xtl="47.49" ytl="105.36" xbr="307.97" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="264" keyframe="1" outside="0" occluded="0" xtl="47.90" ytl="105.36" xbr="308.38" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="265" keyframe="1" outside="0" occluded="0" xtl="48.31" ytl="105.36" xbr="308.79" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="266" keyframe="1" outside="0" occluded="0" xtl="48.74" ytl="105.36" xbr="309.22" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="267" keyframe="1" outside="0" occluded="0" xtl="49.18" ytl="105.36" xbr="309.66" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="268" keyframe="1" outside="0" occluded="0" xtl="49.62" ytl="105.36" xbr="310.10" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="269" keyframe="1" outside="0" occluded="0" xtl="50.07" ytl="105.36" xbr="310.55" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="270" keyframe="1" outside="0" occluded="0" xtl="50.52" ytl="105.36" xbr="311.00" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="271" keyframe="1" outside="0" occluded="0" xtl="50.96" ytl="105.36" xbr="311.44" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="272" keyframe="1" outside="0" occluded="0" xtl="51.41" ytl="105.36" xbr="311.89" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="273" keyframe="1" outside="0" occluded="0" xtl="51.85" ytl="105.36" xbr="312.33" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="274" keyframe="1" outside="0" occluded="0" xtl="52.29" ytl="105.36" xbr="312.77" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="275" keyframe="1" outside="0" occluded="0" xtl="52.72" ytl="105.36" xbr="313.20" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="276" keyframe="1" outside="0" occluded="0" xtl="53.14" ytl="105.36" xbr="313.62" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="277" keyframe="1" outside="0" occluded="0" xtl="53.54" ytl="105.36" xbr="314.02" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="278" keyframe="1" outside="0" occluded="0" xtl="53.94" ytl="105.36" xbr="314.42" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="279" keyframe="1" outside="0" occluded="0" xtl="54.31" ytl="105.36" xbr="314.79" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="280" keyframe="1" outside="0" occluded="0" xtl="54.67" ytl="105.36" xbr="315.15" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="281" keyframe="1" outside="0" occluded="0" xtl="55.01" ytl="105.36" xbr="315.49" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="282" keyframe="1" outside="0" occluded="0" xtl="55.34" ytl="105.36" xbr="315.82" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="283" keyframe="1" outside="0" occluded="0" xtl="55.64" ytl="105.36" xbr="316.12" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="284" keyframe="1" outside="0" occluded="0" xtl="55.91" ytl="105.36" xbr="316.39" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="285" keyframe="1" outside="0" occluded="0" xtl="56.16" ytl="105.36" xbr="316.64" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="286" keyframe="1" outside="0" occluded="0" xtl="56.39" ytl="105.36" xbr="316.87" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="287" keyframe="1" outside="0" occluded="0" xtl="56.59" ytl="105.36" xbr="317.07" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="288" keyframe="1" outside="0" occluded="0" xtl="56.76" ytl="105.36" xbr="317.24" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="289" keyframe="1" outside="0" occluded="0" xtl="56.91" ytl="105.36" xbr="317.39" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="290" keyframe="1" outside="0" occluded="0" xtl="57.03" ytl="105.36" xbr="317.51" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="291" keyframe="1" outside="0" occluded="0" xtl="57.11" ytl="105.36" xbr="317.59" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="292" keyframe="1" outside="0" occluded="0" xtl="57.17" ytl="105.36" xbr="317.65" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="293" keyframe="1" outside="0" occluded="0" xtl="57.20" ytl="105.36" xbr="317.68" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="294" keyframe="1" outside="0" occluded="0" xtl="57.20" ytl="105.36" xbr="317.68" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="295" keyframe="1" outside="0" occluded="0" xtl="57.18" ytl="105.36" xbr="317.66" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="296" keyframe="1" outside="0" occluded="0" xtl="57.12" ytl="105.36" xbr="317.60" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="297" keyframe="1" outside="0" occluded="0" xtl="57.03" ytl="105.36" xbr="317.51" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="298" keyframe="1" outside="0" occluded="0" xtl="56.92" ytl="105.36" xbr="317.40" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="299" keyframe="1" outside="0" occluded="0" xtl="56.78" ytl="105.36" xbr="317.26" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="300" keyframe="1" outside="0" occluded="0" xtl="56.61" ytl="105.36" xbr="317.09" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="301" keyframe="1" outside="0" occluded="0" xtl="56.42" ytl="105.36" xbr="316.90" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="302" keyframe="1" outside="0" occluded="0" xtl="56.21" ytl="105.36" xbr="316.69" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="303" keyframe="1" outside="0" occluded="0" xtl="55.97" ytl="105.36" xbr="316.45" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="304" keyframe="1" outside="0" occluded="0" xtl="55.71" ytl="105.36" xbr="316.19" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="305" keyframe="1" outside="0" occluded="0" xtl="55.43" ytl="105.36" xbr="315.91" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="306" keyframe="1" outside="0" occluded="0" xtl="55.13" ytl="105.36" xbr="315.61" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="307" keyframe="1" outside="0" occluded="0" xtl="54.81" ytl="105.36" xbr="315.29" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="308" keyframe="1" outside="0" occluded="0" xtl="54.48" ytl="105.36" xbr="314.96" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="309" keyframe="1" outside="0" occluded="0" xtl="54.13" ytl="105.36" xbr="314.61" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="310" keyframe="1" outside="0" occluded="0" xtl="53.77" ytl="105.36" xbr="314.25" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="311" keyframe="1" outside="0" occluded="0" xtl="53.40" ytl="105.36" xbr="313.88" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="312" keyframe="1" outside="0" occluded="0" xtl="53.03" ytl="105.36" xbr="313.51" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="313" keyframe="1" outside="0" occluded="0" xtl="52.64" ytl="105.36" xbr="313.12" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="314" keyframe="1" outside="0" occluded="0" xtl="52.26" ytl="105.36" xbr="312.74" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="315" keyframe="1" outside="0" occluded="0" xtl="51.87" ytl="105.36" xbr="312.35" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="316" keyframe="1" outside="0" occluded="0" xtl="51.48" ytl="105.36" xbr="311.96" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="317" keyframe="1" outside="0" occluded="0" xtl="51.09" ytl="105.36" xbr="311.57" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="318" keyframe="1" outside="0" occluded="0" xtl="50.71" ytl="105.36" xbr="311.19" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="319" keyframe="1" outside="0" occluded="0" xtl="50.34" ytl="105.36" xbr="310.82" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="320" keyframe="1" outside="0" occluded="0" xtl="49.97" ytl="105.36" xbr="310.45" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="321" keyframe="1" outside="0" occluded="0" xtl="49.61" ytl="105.36" xbr="310.09" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="322" keyframe="1" outside="0" occluded="0" xtl="49.26" ytl="105.36" xbr="309.74" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="323" keyframe="1" outside="0" occluded="0" xtl="48.93" ytl="105.36" xbr="309.41" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="324" keyframe="1" outside="0" occluded="0" xtl="48.61" ytl="105.36" xbr="309.09" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="325" keyframe="1" outside="0" occluded="0" xtl="48.31" ytl="105.36" xbr="308.79" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="326" keyframe="1" outside="0" occluded="0" xtl="48.03" ytl="105.36" xbr="308.51" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="327" keyframe="1" outside="0" occluded="0" xtl="47.77" ytl="105.36" xbr="308.25" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="328" keyframe="1" outside="0" occluded="0" xtl="47.53" ytl="105.36" xbr="308.01" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="329" keyframe="1" outside="0" occluded="0" xtl="47.32" ytl="105.36" xbr="307.80" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="330" keyframe="1" outside="0" occluded="0" xtl="47.12" ytl="105.36" xbr="307.60" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="331" keyframe="1" outside="0" occluded="0" xtl="46.96" ytl="105.36" xbr="307.44" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="332" keyframe="1" outside="0" occluded="0" xtl="46.82" ytl="105.36" xbr="307.30" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="333" keyframe="1" outside="0" occluded="0" xtl="46.70" ytl="105.36" xbr="307.18" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="334" keyframe="1" outside="0" occluded="0" xtl="46.62" ytl="105.36" xbr="307.10" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="335" keyframe="1" outside="0" occluded="0" xtl="46.56" ytl="105.36" xbr="307.04" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="336" keyframe="1" outside="0" occluded="0" xtl="46.53" ytl="105.36" xbr="307.01" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="337" keyframe="1" outside="0" occluded="0" xtl="46.53" ytl="105.36" xbr="307.01" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="338" keyframe="1" outside="0" occluded="0" xtl="46.56" ytl="105.36" xbr="307.04" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="339" keyframe="1" outside="0" occluded="0" xtl="46.62" ytl="105.36" xbr="307.10" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="340" keyframe="1" outside="0" occluded="0" xtl="46.71" ytl="105.36" xbr="307.19" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="341" keyframe="1" outside="0" occluded="0" xtl="46.83" ytl="105.36" xbr="307.31" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="342" keyframe="1" outside="0" occluded="0" xtl="46.97" ytl="105.36" xbr="307.45" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="343" keyframe="1" outside="0" occluded="0" xtl="47.15" ytl="105.36" xbr="307.63" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="344" keyframe="1" outside="0" occluded="0" xtl="47.35" ytl="105.36" xbr="307.83" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="345" keyframe="1" outside="0" occluded="0" xtl="47.57" ytl="105.36" xbr="308.05" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="346" keyframe="1" outside="0" occluded="0" xtl="47.83" ytl="105.36" xbr="308.31" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="347" keyframe="1" outside="0" occluded="0" xtl="48.10" ytl="105.36" xbr="308.58" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="348" keyframe="1" outside="0" occluded="0" xtl="48.40" ytl="105.36" xbr="308.88" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="349" keyframe="1" outside="0" occluded="0" xtl="48.72" ytl="105.36" xbr="309.20" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="350" keyframe="1" outside="0" occluded="0" xtl="49.06" ytl="105.36" xbr="309.54" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="351" keyframe="1" outside="0" occluded="0" xtl="49.42" ytl="105.36" xbr="309.90" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="352" keyframe="1" outside="0" occluded="0" xtl="49.80" ytl="105.36" xbr="310.28" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="353" keyframe="1" outside="0" occluded="0" xtl="50.19" ytl="105.36" xbr="310.67" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="354" keyframe="1" outside="0" occluded="0" xtl="50.60" ytl="105.36" xbr="311.08" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="355" keyframe="1" outside="0" occluded="0" xtl="51.02" ytl="105.36" xbr="311.50" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="356" keyframe="1" outside="0" occluded="0" xtl="51.45" ytl="105.36" xbr="311.93" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="357" keyframe="1" outside="0" occluded="0" xtl="51.88" ytl="105.36" xbr="312.36" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="358" keyframe="1" outside="0" occluded="0" xtl="52.33" ytl="105.36" xbr="312.81" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="359" keyframe="1" outside="0" occluded="0" xtl="52.77" ytl="105.36" xbr="313.25" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="360" keyframe="1" outside="0" occluded="0" xtl="53.22" ytl="105.36" xbr="313.70" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="361" keyframe="1" outside="0" occluded="0" xtl="53.67" ytl="105.36" xbr="314.15" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="362" keyframe="1" outside="0" occluded="0" xtl="54.12" ytl="105.36" xbr="314.60" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="363" keyframe="1" outside="0" occluded="0" xtl="54.56" ytl="105.36" xbr="315.04" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="364" keyframe="1" outside="0" occluded="0" xtl="55.00" ytl="105.36" xbr="315.48" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="365" keyframe="1" outside="0" occluded="0" xtl="55.42" ytl="105.36" xbr="315.90" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="366" keyframe="1" outside="0" occluded="0" xtl="55.84" ytl="105.36" xbr="316.32" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="367" keyframe="1" outside="0" occluded="0" xtl="56.25" ytl="105.36" xbr="316.73" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="368" keyframe="1" outside="0" occluded="0" xtl="56.64" ytl="105.36" xbr="317.12" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="369" keyframe="1" outside="0" occluded="0" xtl="57.02" ytl="105.36" xbr="317.50" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="370" keyframe="1" outside="0" occluded="0" xtl="57.38" ytl="105.36" xbr="317.86" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="371" keyframe="1" outside="0" occluded="0" xtl="57.72" ytl="105.36" xbr="318.20" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="372" keyframe="1" outside="0" occluded="0" xtl="58.04" ytl="105.36" xbr="318.52" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="373" keyframe="1" outside="0" occluded="0" xtl="58.34" ytl="105.36" xbr="318.82" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="374" keyframe="1" outside="0" occluded="0" xtl="58.62" ytl="105.36" xbr="319.10" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="375" keyframe="1" outside="0" occluded="0" xtl="58.87" ytl="105.36" xbr="319.35" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="376" keyframe="1" outside="0" occluded="0" xtl="59.10" ytl="105.36" xbr="319.58" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="377" keyframe="1" outside="0" occluded="0" xtl="59.30" ytl="105.36" xbr="319.78" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="378" keyframe="1" outside="0" occluded="0" xtl="59.47" ytl="105.36" xbr="319.95" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="379" keyframe="1" outside="0" occluded="0" xtl="59.61" ytl="105.36" xbr="320.09" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="380" keyframe="1" outside="0" occluded="0" xtl="59.73" ytl="105.36" xbr="320.21" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="381" keyframe="1" outside="0" occluded="0" xtl="59.82" ytl="105.36" xbr="320.30" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="382" keyframe="1" outside="0" occluded="0" xtl="59.88" ytl="105.36" xbr="320.36" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="383" keyframe="1" outside="0" occluded="0" xtl="59.91" ytl="105.36" xbr="320.39" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="384" keyframe="1" outside="0" occluded="0" xtl="59.91" ytl="105.36" xbr="320.39" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="385" keyframe="1" outside="0" occluded="0" xtl="59.88" ytl="105.36" xbr="320.36" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="386" keyframe="1" outside="0" occluded="0" xtl="59.82" ytl="105.36" xbr="320.30" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="387" keyframe="1" outside="0" occluded="0" xtl="59.74" ytl="105.36" xbr="320.22" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="388" keyframe="1" outside="0" occluded="0" xtl="59.63" ytl="105.36" xbr="320.11" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="389" keyframe="1" outside="0" occluded="0" xtl="59.49" ytl="105.36" xbr="319.97" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="390" keyframe="1" outside="0" occluded="0" xtl="59.32" ytl="105.36" xbr="319.80" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="391" keyframe="1" outside="0" occluded="0" xtl="59.13" ytl="105.36" xbr="319.61" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="392" keyframe="1" outside="0" occluded="0" xtl="58.91" ytl="105.36" xbr="319.39" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="393" keyframe="1" outside="0" occluded="0" xtl="58.67" ytl="105.36" xbr="319.15" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="394" keyframe="1" outside="0" occluded="0" xtl="58.41" ytl="105.36" xbr="318.89" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="395" keyframe="1" outside="0" occluded="0" xtl="58.13" ytl="105.36" xbr="318.61" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="396" keyframe="1" outside="0" occluded="0" xtl="57.83" ytl="105.36" xbr="318.31" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="397" keyframe="1" outside="0" occluded="0" xtl="57.51" ytl="105.36" xbr="317.99" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="398" keyframe="1" outside="0" occluded="0" xtl="57.18" ytl="105.36" xbr="317.66" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="399" keyframe="1" outside="0" occluded="0" xtl="56.83" ytl="105.36" xbr="317.31" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="400" keyframe="1" outside="0" occluded="0" xtl="56.48" ytl="105.36" xbr="316.96" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="401" keyframe="1" outside="0" occluded="0" xtl="56.11" ytl="105.36" xbr="316.59" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="402" keyframe="1" outside="0" occluded="0" xtl="55.73" ytl="105.36" xbr="316.21" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="403" keyframe="1" outside="0" occluded="0" xtl="55.35" ytl="105.36" xbr="315.83" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="404" keyframe="1" outside="0" occluded="0" xtl="54.96" ytl="105.36" xbr="315.44" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="405" keyframe="1" outside="0" occluded="0" xtl="54.57" ytl="105.36" xbr="315.05" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="406" keyframe="1" outside="0" occluded="0" xtl="54.19" ytl="105.36" xbr="314.67" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="407" keyframe="1" outside="0" occluded="0" xtl="53.80" ytl="105.36" xbr="314.28" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="408" keyframe="1" outside="0" occluded="0" xtl="53.42" ytl="105.36" xbr="313.90" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="409" keyframe="1" outside="0" occluded="0" xtl="53.04" ytl="105.36" xbr="313.52" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="410" keyframe="1" outside="0" occluded="0" xtl="52.67" ytl="105.36" xbr="313.15" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="411" keyframe="1" outside="0" occluded="0" xtl="52.31" ytl="105.36" xbr="312.79" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="412" keyframe="1" outside="0" occluded="0" xtl="51.97" ytl="105.36" xbr="312.45" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="413" keyframe="1" outside="0" occluded="0" xtl="51.64" ytl="105.36" xbr="312.12" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="414" keyframe="1" outside="0" occluded="0" xtl="51.32" ytl="105.36" xbr="311.80" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="415" keyframe="1" outside="0" occluded="0" xtl="51.02" ytl="105.36" xbr="311.50" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="416" keyframe="1" outside="0" occluded="0" xtl="50.74" ytl="105.36" xbr="311.22" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="417" keyframe="1" outside="0" occluded="0" xtl="50.48" ytl="105.36" xbr="310.96" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="418" keyframe="1" outside="0" occluded="0" xtl="50.24" ytl="105.36" xbr="310.72" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="419" keyframe="1" outside="0" occluded="0" xtl="50.02" ytl="105.36" xbr="310.50" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="420" keyframe="1" outside="0" occluded="0" xtl="49.83" ytl="105.36" xbr="310.31" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="421" keyframe="1" outside="0" occluded="0" xtl="49.66" ytl="105.36" xbr="310.14" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="422" keyframe="1" outside="0" occluded="0" xtl="49.52" ytl="105.36" xbr="310.00" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="423" keyframe="1" outside="0" occluded="0" xtl="49.41" ytl="105.36" xbr="309.89" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="424" keyframe="1" outside="0" occluded="0" xtl="49.32" ytl="105.36" xbr="309.80" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="425" keyframe="1" outside="0" occluded="0" xtl="49.27" ytl="105.36" xbr="309.75" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="426" keyframe="1" outside="0" occluded="0" xtl="49.24" ytl="105.36" xbr="309.72" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="427" keyframe="1" outside="0" occluded="0" xtl="49.24" ytl="105.36" xbr="309.72" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="428" keyframe="1" outside="0" occluded="0" xtl="49.27" ytl="105.36" xbr="309.75" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="429" keyframe="1" outside="0" occluded="0" xtl="49.33" ytl="105.36" xbr="309.81" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="430" keyframe="1" outside="0" occluded="0" xtl="49.42" ytl="105.36" xbr="309.90" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="431" keyframe="1" outside="0" occluded="0" xtl="49.53" ytl="105.36" xbr="310.01" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="432" keyframe="1" outside="0" occluded="0" xtl="49.68" ytl="105.36" xbr="310.16" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="433" keyframe="1" outside="0" occluded="0" xtl="49.85" ytl="105.36" xbr="310.33" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="434" keyframe="1" outside="0" occluded="0" xtl="50.05" ytl="105.36" xbr="310.53" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="435" keyframe="1" outside="0" occluded="0" xtl="50.28" ytl="105.36" xbr="310.76" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="436" keyframe="1" outside="0" occluded="0" xtl="50.53" ytl="105.36" xbr="311.01" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="437" keyframe="1" outside="0" occluded="0" xtl="50.81" ytl="105.36" xbr="311.29" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="438" keyframe="1" outside="0" occluded="0" xtl="51.11" ytl="105.36" xbr="311.59" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="439" keyframe="1" outside="0" occluded="0" xtl="51.43" ytl="105.36" xbr="311.91" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="440" keyframe="1" outside="0" occluded="0" xtl="51.77" ytl="105.36" xbr="312.25" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="441" keyframe="1" outside="0" occluded="0" xtl="52.13" ytl="105.36" xbr="312.61" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="442" keyframe="1" outside="0" occluded="0" xtl="52.51" ytl="105.36" xbr="312.99" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="443" keyframe="1" outside="0" occluded="0" xtl="52.90" ytl="105.36" xbr="313.38" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="444" keyframe="1" outside="0" occluded="0" xtl="53.31" ytl="105.36" xbr="313.79" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="445" keyframe="1" outside="0" occluded="0" xtl="53.72" ytl="105.36" xbr="314.20" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="446" keyframe="1" outside="0" occluded="0" xtl="54.15" ytl="105.36" xbr="314.63" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="447" keyframe="1" outside="0" occluded="0" xtl="54.59" ytl="105.36" xbr="315.07" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="448" keyframe="1" outside="0" occluded="0" xtl="55.03" ytl="105.36" xbr="315.51" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="449" keyframe="1" outside="0" occluded="0" xtl="55.48" ytl="105.36" xbr="315.96" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="450" keyframe="1" outside="0" occluded="0" xtl="55.93" ytl="105.36" xbr="316.41" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="451" keyframe="1" outside="0" occluded="0" xtl="56.38" ytl="105.36" xbr="316.86" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="452" keyframe="1" outside="0" occluded="0" xtl="56.82" ytl="105.36" xbr="317.30" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="453" keyframe="1" outside="0" occluded="0" xtl="57.26" ytl="105.36" xbr="317.74" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="454" keyframe="1" outside="0" occluded="0" xtl="57.70" ytl="105.36" xbr="318.18" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="455" keyframe="1" outside="0" occluded="0" xtl="58.13" ytl="105.36" xbr="318.61" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="456" keyframe="1" outside="0" occluded="0" xtl="58.55" ytl="105.36" xbr="319.03" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="457" keyframe="1" outside="0" occluded="0" xtl="58.95" ytl="105.36" xbr="319.43" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="458" keyframe="1" outside="0" occluded="0" xtl="59.35" ytl="105.36" xbr="319.83" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="459" keyframe="1" outside="0" occluded="0" xtl="59.72" ytl="105.36" xbr="320.20" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="460" keyframe="1" outside="0" occluded="0" xtl="60.08" ytl="105.36" xbr="320.56" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="461" keyframe="1" outside="0" occluded="0" xtl="60.43" ytl="105.36" xbr="320.91" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="462" keyframe="1" outside="0" occluded="0" xtl="60.75" ytl="105.36" xbr="321.23" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="463" keyframe="1" outside="0" occluded="0" xtl="61.05" ytl="105.36" xbr="321.53" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="464" keyframe="1" outside="0" occluded="0" xtl="61.32" ytl="105.36" xbr="321.80" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="465" keyframe="1" outside="0" occluded="0" xtl="61.57" ytl="105.36" xbr="322.05" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="466" keyframe="1" outside="0" occluded="0" xtl="61.80" ytl="105.36" xbr="322.28" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="467" keyframe="1" outside="0" occluded="0" xtl="62.00" ytl="105.36" xbr="322.48" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="468" keyframe="1" outside="0" occluded="0" xtl="62.17" ytl="105.36" xbr="322.65" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="469" keyframe="1" outside="0" occluded="0" xtl="62.32" ytl="105.36" xbr="322.80" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="470" keyframe="1" outside="0" occluded="0" xtl="62.44" ytl="105.36" xbr="322.92" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="471" keyframe="1" outside="0" occluded="0" xtl="62.53" ytl="105.36" xbr="323.01" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="472" keyframe="1" outside="0" occluded="0" xtl="62.58" ytl="105.36" xbr="323.06" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="473" keyframe="1" outside="0" occluded="0" xtl="62.61" ytl="105.36" xbr="323.09" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="474" keyframe="1" outside="0" occluded="0" xtl="62.62" ytl="105.36" xbr="323.10" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="475" keyframe="1" outside="0" occluded="0" xtl="62.59" ytl="105.36" xbr="323.07" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="476" keyframe="1" outside="0" occluded="0" xtl="62.53" ytl="105.36" xbr="323.01" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="477" keyframe="1" outside="0" occluded="0" xtl="62.45" ytl="105.36" xbr="322.93" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="478" keyframe="1" outside="0" occluded="0" xtl="62.33" ytl="105.36" xbr="322.81" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="479" keyframe="1" outside="0" occluded="0" xtl="62.19" ytl="105.36" xbr="322.67" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="480" keyframe="1" outside="0" occluded="0" xtl="62.03" ytl="105.36" xbr="322.51" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="481" keyframe="1" outside="0" occluded="0" xtl="61.83" ytl="105.36" xbr="322.31" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="482" keyframe="1" outside="0" occluded="0" xtl="61.62" ytl="105.36" xbr="322.10" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="483" keyframe="1" outside="0" occluded="0" xtl="61.38" ytl="105.36" xbr="321.86" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="484" keyframe="1" outside="0" occluded="0" xtl="61.12" ytl="105.36" xbr="321.60" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="485" keyframe="1" outside="0" occluded="0" xtl="60.84" ytl="105.36" xbr="321.32" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="486" keyframe="1" outside="0" occluded="0" xtl="60.54" ytl="105.36" xbr="321.02" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="487" keyframe="1" outside="0" occluded="0" xtl="60.22" ytl="105.36" xbr="320.70" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="488" keyframe="1" outside="0" occluded="0" xtl="59.89" ytl="105.36" xbr="320.37" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="489" keyframe="1" outside="0" occluded="0" xtl="59.54" ytl="105.36" xbr="320.02" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="490" keyframe="1" outside="0" occluded="0" xtl="59.18" ytl="105.36" xbr="319.66" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="491" keyframe="1" outside="0" occluded="0" xtl="58.81" ytl="105.36" xbr="319.29" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="492" keyframe="1" outside="0" occluded="0" xtl="58.44" ytl="105.36" xbr="318.92" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="493" keyframe="1" outside="0" occluded="0" xtl="58.05" ytl="105.36" xbr="318.53" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="494" keyframe="1" outside="0" occluded="0" xtl="57.67" ytl="105.36" xbr="318.15" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="495" keyframe="1" outside="0" occluded="0" xtl="57.28" ytl="105.36" xbr="317.76" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="496" keyframe="1" outside="0" occluded="0" xtl="56.89" ytl="105.36" xbr="317.37" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="497" keyframe="1" outside="0" occluded="0" xtl="56.50" ytl="105.36" xbr="316.98" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="498" keyframe="1" outside="0" occluded="0" xtl="56.12" ytl="105.36" xbr="316.60" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="499" keyframe="1" outside="0" occluded="0" xtl="55.75" ytl="105.36" xbr="316.23" ybr="473.88" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
  </track>
  <track id="1" label="face" source="manual" group_id="1">
    <box frame="0" keyframe="1" outside="0" occluded="0" xtl="162.28" ytl="137.18" xbr="232.58" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="1" keyframe="1" outside="0" occluded="0" xtl="162.73" ytl="137.18" xbr="233.03" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="2" keyframe="1" outside="0" occluded="0" xtl="163.18" ytl="137.18" xbr="233.48" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="3" keyframe="1" outside="0" occluded="0" xtl="163.62" ytl="137.18" xbr="233.92" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="4" keyframe="1" outside="0" occluded="0" xtl="164.05" ytl="137.18" xbr="234.35" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="5" keyframe="1" outside="0" occluded="0" xtl="164.48" ytl="137.18" xbr="234.78" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="6" keyframe="1" outside="0" occluded="0" xtl="164.90" ytl="137.18" xbr="235.20" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="7" keyframe="1" outside="0" occluded="0" xtl="165.31" ytl="137.18" xbr="235.61" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="8" keyframe="1" outside="0" occluded="0" xtl="165.70" ytl="137.18" xbr="236.00" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="9" keyframe="1" outside="0" occluded="0" xtl="166.08" ytl="137.18" xbr="236.38" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="10" keyframe="1" outside="0" occluded="0" xtl="166.44" ytl="137.18" xbr="236.74" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="11" keyframe="1" outside="0" occluded="0" xtl="166.78" ytl="137.18" xbr="237.08" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="12" keyframe="1" outside="0" occluded="0" xtl="167.10" ytl="137.18" xbr="237.40" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="13" keyframe="1" outside="0" occluded="0" xtl="167.40" ytl="137.18" xbr="237.70" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="14" keyframe="1" outside="0" occluded="0" xtl="167.68" ytl="137.18" xbr="237.98" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="15" keyframe="1" outside="0" occluded="0" xtl="167.93" ytl="137.18" xbr="238.23" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="16" keyframe="1" outside="0" occluded="0" xtl="168.15" ytl="137.18" xbr="238.45" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="17" keyframe="1" outside="0" occluded="0" xtl="168.35" ytl="137.18" xbr="238.65" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="18" keyframe="1" outside="0" occluded="0" xtl="168.53" ytl="137.18" xbr="238.83" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="19" keyframe="1" outside="0" occluded="0" xtl="168.67" ytl="137.18" xbr="238.97" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="20" keyframe="1" outside="0" occluded="0" xtl="168.79" ytl="137.18" xbr="239.09" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="21" keyframe="1" outside="0" occluded="0" xtl="168.88" ytl="137.18" xbr="239.18" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="22" keyframe="1" outside="0" occluded="0" xtl="168.94" ytl="137.18" xbr="239.24" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="23" keyframe="1" outside="0" occluded="0" xtl="168.97" ytl="137.18" xbr="239.27" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="24" keyframe="1" outside="0" occluded="0" xtl="168.97" ytl="137.18" xbr="239.27" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="25" keyframe="1" outside="0" occluded="0" xtl="168.94" ytl="137.18" xbr="239.24" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="26" keyframe="1" outside="0" occluded="0" xtl="168.88" ytl="137.18" xbr="239.18" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="27" keyframe="1" outside="0" occluded="0" xtl="168.80" ytl="137.18" xbr="239.10" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="28" keyframe="1" outside="0" occluded="0" xtl="168.68" ytl="137.18" xbr="238.98" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="29" keyframe="1" outside="0" occluded="0" xtl="168.54" ytl="137.18" xbr="238.84" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="30" keyframe="1" outside="0" occluded="0" xtl="168.38" ytl="137.18" xbr="238.68" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="31" keyframe="1" outside="0" occluded="0" xtl="168.19" ytl="137.18" xbr="238.49" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="32" keyframe="1" outside="0" occluded="0" xtl="167.97" ytl="137.18" xbr="238.27" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="33" keyframe="1" outside="0" occluded="0" xtl="167.73" ytl="137.18" xbr="238.03" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="34" keyframe="1" outside="0" occluded="0" xtl="167.47" ytl="137.18" xbr="237.77" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="35" keyframe="1" outside="0" occluded="0" xtl="167.19" ytl="137.18" xbr="237.49" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="36" keyframe="1" outside="0" occluded="0" xtl="166.89" ytl="137.18" xbr="237.19" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="37" keyframe="1" outside="0" occluded="0" xtl="166.57" ytl="137.18" xbr="236.87" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="38" keyframe="1" outside="0" occluded="0" xtl="166.24" ytl="137.18" xbr="236.54" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="39" keyframe="1" outside="0" occluded="0" xtl="165.89" ytl="137.18" xbr="236.19" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="40" keyframe="1" outside="0" occluded="0" xtl="165.53" ytl="137.18" xbr="235.83" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="41" keyframe="1" outside="0" occluded="0" xtl="165.17" ytl="137.18" xbr="235.47" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="42" keyframe="1" outside="0" occluded="0" xtl="164.79" ytl="137.18" xbr="235.09" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="43" keyframe="1" outside="0" occluded="0" xtl="164.41" ytl="137.18" xbr="234.71" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="44" keyframe="1" outside="0" occluded="0" xtl="164.02" ytl="137.18" xbr="234.32" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="45" keyframe="1" outside="0" occluded="0" xtl="163.63" ytl="137.18" xbr="233.93" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="46" keyframe="1" outside="0" occluded="0" xtl="163.24" ytl="137.18" xbr="233.54" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="47" keyframe="1" outside="0" occluded="0" xtl="162.86" ytl="137.18" xbr="233.16" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="48" keyframe="1" outside="0" occluded="0" xtl="162.48" ytl="137.18" xbr="232.78" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="49" keyframe="1" outside="0" occluded="0" xtl="162.10" ytl="137.18" xbr="232.40" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="50" keyframe="1" outside="0" occluded="0" xtl="161.73" ytl="137.18" xbr="232.03" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="51" keyframe="1" outside="0" occluded="0" xtl="161.37" ytl="137.18" xbr="231.67" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="52" keyframe="1" outside="0" occluded="0" xtl="161.03" ytl="137.18" xbr="231.33" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="53" keyframe="1" outside="0" occluded="0" xtl="160.69" ytl="137.18" xbr="230.99" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="54" keyframe="1" outside="0" occluded="0" xtl="160.38" ytl="137.18" xbr="230.68" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="55" keyframe="1" outside="0" occluded="0" xtl="160.08" ytl="137.18" xbr="230.38" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="56" keyframe="1" outside="0" occluded="0" xtl="159.80" ytl="137.18" xbr="230.10" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="57" keyframe="1" outside="0" occluded="0" xtl="159.53" ytl="137.18" xbr="229.83" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="58" keyframe="1" outside="0" occluded="0" xtl="159.30" ytl="137.18" xbr="229.60" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="59" keyframe="1" outside="0" occluded="0" xtl="159.08" ytl="137.18" xbr="229.38" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="60" keyframe="1" outside="0" occluded="0" xtl="158.89" ytl="137.18" xbr="229.19" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="61" keyframe="1" outside="0" occluded="0" xtl="158.72" ytl="137.18" xbr="229.02" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="62" keyframe="1" outside="0" occluded="0" xtl="158.58" ytl="137.18" xbr="228.88" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="63" keyframe="1" outside="0" occluded="0" xtl="158.47" ytl="137.18" xbr="228.77" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="64" keyframe="1" outside="0" occluded="0" xtl="158.38" ytl="137.18" xbr="228.68" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="65" keyframe="1" outside="0" occluded="0" xtl="158.33" ytl="137.18" xbr="228.63" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="66" keyframe="1" outside="0" occluded="0" xtl="158.30" ytl="137.18" xbr="228.60" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="67" keyframe="1" outside="0" occluded="0" xtl="158.30" ytl="137.18" xbr="228.60" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="68" keyframe="1" outside="0" occluded="0" xtl="158.33" ytl="137.18" xbr="228.63" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="69" keyframe="1" outside="0" occluded="0" xtl="158.39" ytl="137.18" xbr="228.69" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="70" keyframe="1" outside="0" occluded="0" xtl="158.48" ytl="137.18" xbr="228.78" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="71" keyframe="1" outside="0" occluded="0" xtl="158.59" ytl="137.18" xbr="228.89" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="72" keyframe="1" outside="0" occluded="0" xtl="158.74" ytl="137.18" xbr="229.04" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="73" keyframe="1" outside="0" occluded="0" xtl="158.91" ytl="137.18" xbr="229.21" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="74" keyframe="1" outside="0" occluded="0" xtl="159.11" ytl="137.18" xbr="229.41" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="75" keyframe="1" outside="0" occluded="0" xtl="159.34" ytl="137.18" xbr="229.64" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="76" keyframe="1" outside="0" occluded="0" xtl="159.59" ytl="137.18" xbr="229.89" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="77" keyframe="1" outside="0" occluded="0" xtl="159.87" ytl="137.18" xbr="230.17" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="78" keyframe="1" outside="0" occluded="0" xtl="160.17" ytl="137.18" xbr="230.47" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="79" keyframe="1" outside="0" occluded="0" xtl="160.49" ytl="137.18" xbr="230.79" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="80" keyframe="1" outside="0" occluded="0" xtl="160.83" ytl="137.18" xbr="231.13" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="81" keyframe="1" outside="0" occluded="0" xtl="161.19" ytl="137.18" xbr="231.49" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="82" keyframe="1" outside="0" occluded="0" xtl="161.57" ytl="137.18" xbr="231.87" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="83" keyframe="1" outside="0" occluded="0" xtl="161.96" ytl="137.18" xbr="232.26" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="84" keyframe="1" outside="0" occluded="0" xtl="162.36" ytl="137.18" xbr="232.66" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="85" keyframe="1" outside="0" occluded="0" xtl="162.78" ytl="137.18" xbr="233.08" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="86" keyframe="1" outside="0" occluded="0" xtl="163.21" ytl="137.18" xbr="233.51" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="87" keyframe="1" outside="0" occluded="0" xtl="163.65" ytl="137.18" xbr="233.95" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="88" keyframe="1" outside="0" occluded="0" xtl="164.09" ytl="137.18" xbr="234.39" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="89" keyframe="1" outside="0" occluded="0" xtl="164.54" ytl="137.18" xbr="234.84" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="90" keyframe="1" outside="0" occluded="0" xtl="164.99" ytl="137.18" xbr="235.29" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="91" keyframe="1" outside="0" occluded="0" xtl="165.43" ytl="137.18" xbr="235.73" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="92" keyframe="1" outside="0" occluded="0" xtl="165.88" ytl="137.18" xbr="236.18" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="93" keyframe="1" outside="0" occluded="0" xtl="166.32" ytl="137.18" xbr="236.62" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="94" keyframe="1" outside="0" occluded="0" xtl="166.76" ytl="137.18" xbr="237.06" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="95" keyframe="1" outside="0" occluded="0" xtl="167.19" ytl="137.18" xbr="237.49" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="96" keyframe="1" outside="0" occluded="0" xtl="167.61" ytl="137.18" xbr="237.91" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="97" keyframe="1" outside="0" occluded="0" xtl="168.01" ytl="137.18" xbr="238.31" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="98" keyframe="1" outside="0" occluded="0" xtl="168.41" ytl="137.18" xbr="238.71" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="99" keyframe="1" outside="0" occluded="0" xtl="168.78" ytl="137.18" xbr="239.08" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="100" keyframe="1" outside="0" occluded="0" xtl="169.14" ytl="137.18" xbr="239.44" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="101" keyframe="1" outside="0" occluded="0" xtl="169.48" ytl="137.18" xbr="239.78" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="102" keyframe="1" outside="0" occluded="0" xtl="169.81" ytl="137.18" xbr="240.11" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="103" keyframe="1" outside="0" occluded="0" xtl="170.10" ytl="137.18" xbr="240.40" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="104" keyframe="1" outside="0" occluded="0" xtl="170.38" ytl="137.18" xbr="240.68" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="105" keyframe="1" outside="0" occluded="0" xtl="170.63" ytl="137.18" xbr="240.93" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="106" keyframe="1" outside="0" occluded="0" xtl="170.86" ytl="137.18" xbr="241.16" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="107" keyframe="1" outside="0" occluded="0" xtl="171.06" ytl="137.18" xbr="241.36" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="108" keyframe="1" outside="0" occluded="0" xtl="171.23" ytl="137.18" xbr="241.53" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="109" keyframe="1" outside="0" occluded="0" xtl="171.38" ytl="137.18" xbr="241.68" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="110" keyframe="1" outside="0" occluded="0" xtl="171.50" ytl="137.18" xbr="241.80" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="111" keyframe="1" outside="0" occluded="0" xtl="171.58" ytl="137.18" xbr="241.88" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="112" keyframe="1" outside="0" occluded="0" xtl="171.64" ytl="137.18" xbr="241.94" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="113" keyframe="1" outside="0" occluded="0" xtl="171.67" ytl="137.18" xbr="241.97" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="114" keyframe="1" outside="0" occluded="0" xtl="171.67" ytl="137.18" xbr="241.97" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="115" keyframe="1" outside="0" occluded="0" xtl="171.65" ytl="137.18" xbr="241.95" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="116" keyframe="1" outside="0" occluded="0" xtl="171.59" ytl="137.18" xbr="241.89" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="117" keyframe="1" outside="0" occluded="0" xtl="171.50" ytl="137.18" xbr="241.80" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="118" keyframe="1" outside="0" occluded="0" xtl="171.39" ytl="137.18" xbr="241.69" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="119" keyframe="1" outside="0" occluded="0" xtl="171.25" ytl="137.18" xbr="241.55" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="120" keyframe="1" outside="0" occluded="0" xtl="171.08" ytl="137.18" xbr="241.38" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="121" keyframe="1" outside="0" occluded="0" xtl="170.89" ytl="137.18" xbr="241.19" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="122" keyframe="1" outside="0" occluded="0" xtl="170.68" ytl="137.18" xbr="240.98" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="123" keyframe="1" outside="0" occluded="0" xtl="170.44" ytl="137.18" xbr="240.74" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="124" keyframe="1" outside="0" occluded="0" xtl="170.18" ytl="137.18" xbr="240.48" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="125" keyframe="1" outside="0" occluded="0" xtl="169.89" ytl="137.18" xbr="240.19" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="126" keyframe="1" outside="0" occluded="0" xtl="169.59" ytl="137.18" xbr="239.89" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="127" keyframe="1" outside="0" occluded="0" xtl="169.28" ytl="137.18" xbr="239.58" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="128" keyframe="1" outside="0" occluded="0" xtl="168.94" ytl="137.18" xbr="239.24" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="129" keyframe="1" outside="0" occluded="0" xtl="168.60" ytl="137.18" xbr="238.90" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="130" keyframe="1" outside="0" occluded="0" xtl="168.24" ytl="137.18" xbr="238.54" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="131" keyframe="1" outside="0" occluded="0" xtl="167.87" ytl="137.18" xbr="238.17" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="132" keyframe="1" outside="0" occluded="0" xtl="167.50" ytl="137.18" xbr="237.80" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="133" keyframe="1" outside="0" occluded="0" xtl="167.11" ytl="137.18" xbr="237.41" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="134" keyframe="1" outside="0" occluded="0" xtl="166.73" ytl="137.18" xbr="237.03" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="135" keyframe="1" outside="0" occluded="0" xtl="166.34" ytl="137.18" xbr="236.64" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="136" keyframe="1" outside="0" occluded="0" xtl="165.95" ytl="137.18" xbr="236.25" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="137" keyframe="1" outside="0" occluded="0" xtl="165.56" ytl="137.18" xbr="235.86" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="138" keyframe="1" outside="0" occluded="0" xtl="165.18" ytl="137.18" xbr="235.48" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="139" keyframe="1" outside="0" occluded="0" xtl="164.80" ytl="137.18" xbr="235.10" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="140" keyframe="1" outside="0" occluded="0" xtl="164.44" ytl="137.18" xbr="234.74" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="141" keyframe="1" outside="0" occluded="0" xtl="164.08" ytl="137.18" xbr="234.38" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="142" keyframe="1" outside="0" occluded="0" xtl="163.73" ytl="137.18" xbr="234.03" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="143" keyframe="1" outside="0" occluded="0" xtl="163.40" ytl="137.18" xbr="233.70" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="144" keyframe="1" outside="0" occluded="0" xtl="163.08" ytl="137.18" xbr="233.38" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="145" keyframe="1" outside="0" occluded="0" xtl="162.78" ytl="137.18" xbr="233.08" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="146" keyframe="1" outside="0" occluded="0" xtl="162.50" ytl="137.18" xbr="232.80" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="147" keyframe="1" outside="0" occluded="0" xtl="162.24" ytl="137.18" xbr="232.54" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="148" keyframe="1" outside="0" occluded="0" xtl="162.00" ytl="137.18" xbr="232.30" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="149" keyframe="1" outside="0" occluded="0" xtl="161.78" ytl="137.18" xbr="232.08" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="150" keyframe="1" outside="0" occluded="0" xtl="161.59" ytl="137.18" xbr="231.89" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="151" keyframe="1" outside="0" occluded="0" xtl="161.43" ytl="137.18" xbr="231.73" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="152" keyframe="1" outside="0" occluded="0" xtl="161.29" ytl="137.18" xbr="231.59" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="153" keyframe="1" outside="0" occluded="0" xtl="161.17" ytl="137.18" xbr="231.47" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="154" keyframe="1" outside="0" occluded="0" xtl="161.09" ytl="137.18" xbr="231.39" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="155" keyframe="1" outside="0" occluded="0" xtl="161.03" ytl="137.18" xbr="231.33" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="156" keyframe="1" outside="0" occluded="0" xtl="161.00" ytl="137.18" xbr="231.30" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="157" keyframe="1" outside="0" occluded="0" xtl="161.00" ytl="137.18" xbr="231.30" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="158" keyframe="1" outside="0" occluded="0" xtl="161.03" ytl="137.18" xbr="231.33" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="159" keyframe="1" outside="0" occluded="0" xtl="161.09" ytl="137.18" xbr="231.39" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="160" keyframe="1" outside="0" occluded="0" xtl="161.18" ytl="137.18" xbr="231.48" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="161" keyframe="1" outside="0" occluded="0" xtl="161.30" ytl="137.18" xbr="231.60" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="162" keyframe="1" outside="0" occluded="0" xtl="161.44" ytl="137.18" xbr="231.74" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="163" keyframe="1" outside="0" occluded="0" xtl="161.62" ytl="137.18" xbr="231.92" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="164" keyframe="1" outside="0" occluded="0" xtl="161.82" ytl="137.18" xbr="232.12" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="165" keyframe="1" outside="0" occluded="0" xtl="162.04" ytl="137.18" xbr="232.34" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="166" keyframe="1" outside="0" occluded="0" xtl="162.30" ytl="137.18" xbr="232.60" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="167" keyframe="1" outside="0" occluded="0" xtl="162.57" ytl="137.18" xbr="232.87" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="168" keyframe="1" outside="0" occluded="0" xtl="162.87" ytl="137.18" xbr="233.17" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="169" keyframe="1" outside="0" occluded="0" xtl="163.19" ytl="137.18" xbr="233.49" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="170" keyframe="1" outside="0" occluded="0" xtl="163.53" ytl="137.18" xbr="233.83" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="171" keyframe="1" outside="0" occluded="1" xtl="163.89" ytl="137.18" xbr="234.19" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="172" keyframe="1" outside="0" occluded="1" xtl="164.27" ytl="137.18" xbr="234.57" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="173" keyframe="1" outside="0" occluded="1" xtl="164.66" ytl="137.18" xbr="234.96" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="174" keyframe="1" outside="0" occluded="1" xtl="165.07" ytl="137.18" xbr="235.37" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="175" keyframe="1" outside="0" occluded="1" xtl="165.49" ytl="137.18" xbr="235.79" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="176" keyframe="1" outside="0" occluded="1" xtl="165.92" ytl="137.18" xbr="236.22" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="177" keyframe="1" outside="0" occluded="1" xtl="166.35" ytl="137.18" xbr="236.65" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="178" keyframe="1" outside="0" occluded="1" xtl="166.80" ytl="137.18" xbr="237.10" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="179" keyframe="1" outside="0" occluded="1" xtl="167.24" ytl="137.18" xbr="237.54" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="180" keyframe="1" outside="0" occluded="1" xtl="167.69" ytl="137.18" xbr="237.99" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="181" keyframe="1" outside="0" occluded="1" xtl="168.14" ytl="137.18" xbr="238.44" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="182" keyframe="1" outside="0" occluded="1" xtl="168.59" ytl="137.18" xbr="238.89" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="183" keyframe="1" outside="0" occluded="1" xtl="169.03" ytl="137.18" xbr="239.33" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="184" keyframe="1" outside="0" occluded="1" xtl="169.46" ytl="137.18" xbr="239.76" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="185" keyframe="1" outside="0" occluded="1" xtl="169.89" ytl="137.18" xbr="240.19" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="186" keyframe="1" outside="0" occluded="1" xtl="170.31" ytl="137.18" xbr="240.61" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="187" keyframe="1" outside="0" occluded="1" xtl="170.72" ytl="137.18" xbr="241.02" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="188" keyframe="1" outside="0" occluded="1" xtl="171.11" ytl="137.18" xbr="241.41" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="189" keyframe="1" outside="0" occluded="1" xtl="171.49" ytl="137.18" xbr="241.79" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="190" keyframe="1" outside="0" occluded="1" xtl="171.85" ytl="137.18" xbr="242.15" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="191" keyframe="1" outside="0" occluded="1" xtl="172.19" ytl="137.18" xbr="242.49" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="192" keyframe="1" outside="0" occluded="1" xtl="172.51" ytl="137.18" xbr="242.81" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="193" keyframe="1" outside="0" occluded="1" xtl="172.81" ytl="137.18" xbr="243.11" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="194" keyframe="1" outside="0" occluded="1" xtl="173.09" ytl="137.18" xbr="243.39" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="195" keyframe="1" outside="0" occluded="1" xtl="173.34" ytl="137.18" xbr="243.64" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="196" keyframe="1" outside="0" occluded="1" xtl="173.56" ytl="137.18" xbr="243.86" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="197" keyframe="1" outside="0" occluded="1" xtl="173.76" ytl="137.18" xbr="244.06" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="198" keyframe="1" outside="0" occluded="1" xtl="173.94" ytl="137.18" xbr="244.24" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="199" keyframe="1" outside="0" occluded="1" xtl="174.08" ytl="137.18" xbr="244.38" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="200" keyframe="1" outside="0" occluded="1" xtl="174.20" ytl="137.18" xbr="244.50" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="201" keyframe="1" outside="0" occluded="1" xtl="174.29" ytl="137.18" xbr="244.59" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="202" keyframe="1" outside="0" occluded="1" xtl="174.35" ytl="137.18" xbr="244.65" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="203" keyframe="1" outside="0" occluded="1" xtl="174.38" ytl="137.18" xbr="244.68" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="204" keyframe="1" outside="0" occluded="1" xtl="174.38" ytl="137.18" xbr="244.68" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="205" keyframe="1" outside="0" occluded="1" xtl="174.35" ytl="137.18" xbr="244.65" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="206" keyframe="1" outside="0" occluded="1" xtl="174.29" ytl="137.18" xbr="244.59" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="207" keyframe="1" outside="0" occluded="1" xtl="174.21" ytl="137.18" xbr="244.51" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="208" keyframe="1" outside="0" occluded="1" xtl="174.10" ytl="137.18" xbr="244.40" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="209" keyframe="1" outside="0" occluded="1" xtl="173.96" ytl="137.18" xbr="244.26" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="210" keyframe="1" outside="0" occluded="1" xtl="173.79" ytl="137.18" xbr="244.09" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="211" keyframe="1" outside="0" occluded="1" xtl="173.60" ytl="137.18" xbr="243.90" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="212" keyframe="1" outside="0" occluded="1" xtl="173.38" ytl="137.18" xbr="243.68" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="213" keyframe="1" outside="0" occluded="1" xtl="173.14" ytl="137.18" xbr="243.44" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="214" keyframe="1" outside="0" occluded="1" xtl="172.88" ytl="137.18" xbr="243.18" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="215" keyframe="1" outside="0" occluded="1" xtl="172.60" ytl="137.18" xbr="242.90" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="216" keyframe="1" outside="0" occluded="1" xtl="172.30" ytl="137.18" xbr="242.60" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="217" keyframe="1" outside="0" occluded="1" xtl="171.98" ytl="137.18" xbr="242.28" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="218" keyframe="1" outside="0" occluded="1" xtl="171.65" ytl="137.18" xbr="241.95" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="219" keyframe="1" outside="0" occluded="1" xtl="171.30" ytl="137.18" xbr="241.60" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="220" keyframe="1" outside="0" occluded="1" xtl="170.95" ytl="137.18" xbr="241.25" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="221" keyframe="1" outside="0" occluded="1" xtl="170.58" ytl="137.18" xbr="240.88" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="222" keyframe="1" outside="0" occluded="1" xtl="170.20" ytl="137.18" xbr="240.50" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="223" keyframe="1" outside="0" occluded="1" xtl="169.82" ytl="137.18" xbr="240.12" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="224" keyframe="1" outside="0" occluded="1" xtl="169.43" ytl="137.18" xbr="239.73" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="225" keyframe="1" outside="0" occluded="1" xtl="169.04" ytl="137.18" xbr="239.34" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="226" keyframe="1" outside="0" occluded="1" xtl="168.66" ytl="137.18" xbr="238.96" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="227" keyframe="1" outside="0" occluded="1" xtl="168.27" ytl="137.18" xbr="238.57" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="228" keyframe="1" outside="0" occluded="1" xtl="167.89" ytl="137.18" xbr="238.19" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="229" keyframe="1" outside="0" occluded="1" xtl="167.51" ytl="137.18" xbr="237.81" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="230" keyframe="1" outside="0" occluded="0" xtl="167.14" ytl="137.18" xbr="237.44" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="231" keyframe="1" outside="0" occluded="0" xtl="166.78" ytl="137.18" xbr="237.08" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="232" keyframe="1" outside="0" occluded="0" xtl="166.44" ytl="137.18" xbr="236.74" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="233" keyframe="1" outside="0" occluded="0" xtl="166.10" ytl="137.18" xbr="236.40" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="234" keyframe="1" outside="0" occluded="0" xtl="165.79" ytl="137.18" xbr="236.09" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="235" keyframe="1" outside="0" occluded="0" xtl="165.49" ytl="137.18" xbr="235.79" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="236" keyframe="1" outside="0" occluded="0" xtl="165.21" ytl="137.18" xbr="235.51" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="237" keyframe="1" outside="0" occluded="0" xtl="164.95" ytl="137.18" xbr="235.25" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="238" keyframe="1" outside="0" occluded="0" xtl="164.71" ytl="137.18" xbr="235.01" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="239" keyframe="1" outside="0" occluded="0" xtl="164.49" ytl="137.18" xbr="234.79" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="240" keyframe="1" outside="0" occluded="0" xtl="164.30" ytl="137.18" xbr="234.60" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="241" keyframe="1" outside="0" occluded="0" xtl="164.13" ytl="137.18" xbr="234.43" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="242" keyframe="1" outside="0" occluded="0" xtl="163.99" ytl="137.18" xbr="234.29" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="243" keyframe="1" outside="0" occluded="0" xtl="163.88" ytl="137.18" xbr="234.18" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="244" keyframe="1" outside="0" occluded="0" xtl="163.79" ytl="137.18" xbr="234.09" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="245" keyframe="1" outside="0" occluded="0" xtl="163.74" ytl="137.18" xbr="234.04" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="246" keyframe="1" outside="0" occluded="0" xtl="163.71" ytl="137.18" xbr="234.01" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="247" keyframe="1" outside="0" occluded="0" xtl="163.71" ytl="137.18" xbr="234.01" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="248" keyframe="1" outside="0" occluded="0" xtl="163.74" ytl="137.18" xbr="234.04" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="249" keyframe="1" outside="0" occluded="0" xtl="163.80" ytl="137.18" xbr="234.10" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="250" keyframe="1" outside="0" occluded="0" xtl="163.89" ytl="137.18" xbr="234.19" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="251" keyframe="1" outside="0" occluded="0" xtl="164.00" ytl="137.18" xbr="234.30" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="252" keyframe="1" outside="0" occluded="0" xtl="164.15" ytl="137.18" xbr="234.45" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="253" keyframe="1" outside="0" occluded="0" xtl="164.32" ytl="137.18" xbr="234.62" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="254" keyframe="1" outside="0" occluded="0" xtl="164.52" ytl="137.18" xbr="234.82" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="255" keyframe="1" outside="0" occluded="0" xtl="164.75" ytl="137.18" xbr="235.05" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="256" keyframe="1" outside="0" occluded="0" xtl="165.00" ytl="137.18" xbr="235.30" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="257" keyframe="1" outside="0" occluded="0" xtl="165.28" ytl="137.18" xbr="235.58" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="258" keyframe="1" outside="0" occluded="0" xtl="165.58" ytl="137.18" xbr="235.88" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="259" keyframe="1" outside="0" occluded="0" xtl="165.90" ytl="137.18" xbr="236.20" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="260" keyframe="1" outside="0" occluded="0" xtl="166.24" ytl="137.18" xbr="236.54" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="261" keyframe="1" outside="0" occluded="0" xtl="166.60" ytl="137.18" xbr="236.90" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="262" keyframe="1" outside="0" occluded="0" xtl="166.98" ytl="137.18" xbr="237.28" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="263" keyframe="1" outside="0" occluded="0" xtl="167.37" ytl="137.18" xbr="237.67" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="264" keyframe="1" outside="0" occluded="0" xtl="167.78" ytl="137.18" xbr="238.08" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="265" keyframe="1" outside="0" occluded="0" xtl="168.19" ytl="137.18" xbr="238.49" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="266" keyframe="1" outside="0" occluded="0" xtl="168.62" ytl="137.18" xbr="238.92" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="267" keyframe="1" outside="0" occluded="0" xtl="169.06" ytl="137.18" xbr="239.36" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="268" keyframe="1" outside="0" occluded="0" xtl="169.50" ytl="137.18" xbr="239.80" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="269" keyframe="1" outside="0" occluded="0" xtl="169.95" ytl="137.18" xbr="240.25" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="270" keyframe="1" outside="0" occluded="0" xtl="170.40" ytl="137.18" xbr="240.70" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="271" keyframe="1" outside="0" occluded="0" xtl="170.84" ytl="137.18" xbr="241.14" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="272" keyframe="1" outside="0" occluded="0" xtl="171.29" ytl="137.18" xbr="241.59" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="273" keyframe="1" outside="0" occluded="0" xtl="171.73" ytl="137.18" xbr="242.03" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="274" keyframe="1" outside="0" occluded="0" xtl="172.17" ytl="137.18" xbr="242.47" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="275" keyframe="1" outside="0" occluded="0" xtl="172.60" ytl="137.18" xbr="242.90" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="276" keyframe="1" outside="0" occluded="0" xtl="173.02" ytl="137.18" xbr="243.32" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="277" keyframe="1" outside="0" occluded="0" xtl="173.42" ytl="137.18" xbr="243.72" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="278" keyframe="1" outside="0" occluded="0" xtl="173.82" ytl="137.18" xbr="244.12" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="279" keyframe="1" outside="0" occluded="0" xtl="174.19" ytl="137.18" xbr="244.49" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="280" keyframe="1" outside="0" occluded="0" xtl="174.55" ytl="137.18" xbr="244.85" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="281" keyframe="1" outside="0" occluded="0" xtl="174.89" ytl="137.18" xbr="245.19" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="282" keyframe="1" outside="0" occluded="0" xtl="175.22" ytl="137.18" xbr="245.52" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="283" keyframe="1" outside="0" occluded="0" xtl="175.52" ytl="137.18" xbr="245.82" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="284" keyframe="1" outside="0" occluded="0" xtl="175.79" ytl="137.18" xbr="246.09" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="285" keyframe="1" outside="0" occluded="0" xtl="176.04" ytl="137.18" xbr="246.34" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="286" keyframe="1" outside="0" occluded="0" xtl="176.27" ytl="137.18" xbr="246.57" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="287" keyframe="1" outside="0" occluded="0" xtl="176.47" ytl="137.18" xbr="246.77" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="288" keyframe="1" outside="0" occluded="0" xtl="176.64" ytl="137.18" xbr="246.94" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="289" keyframe="1" outside="0" occluded="0" xtl="176.79" ytl="137.18" xbr="247.09" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="290" keyframe="1" outside="0" occluded="0" xtl="176.91" ytl="137.18" xbr="247.21" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="291" keyframe="1" outside="0" occluded="0" xtl="176.99" ytl="137.18" xbr="247.29" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="292" keyframe="1" outside="0" occluded="0" xtl="177.05" ytl="137.18" xbr="247.35" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="293" keyframe="1" outside="0" occluded="0" xtl="177.08" ytl="137.18" xbr="247.38" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="294" keyframe="1" outside="0" occluded="0" xtl="177.08" ytl="137.18" xbr="247.38" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="295" keyframe="1" outside="0" occluded="0" xtl="177.06" ytl="137.18" xbr="247.36" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="296" keyframe="1" outside="0" occluded="0" xtl="177.00" ytl="137.18" xbr="247.30" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="297" keyframe="1" outside="0" occluded="0" xtl="176.91" ytl="137.18" xbr="247.21" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="298" keyframe="1" outside="0" occluded="0" xtl="176.80" ytl="137.18" xbr="247.10" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="299" keyframe="1" outside="0" occluded="0" xtl="176.66" ytl="137.18" xbr="246.96" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="300" keyframe="1" outside="0" occluded="0" xtl="176.49" ytl="137.18" xbr="246.79" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="301" keyframe="1" outside="0" occluded="0" xtl="176.30" ytl="137.18" xbr="246.60" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="302" keyframe="1" outside="0" occluded="0" xtl="176.09" ytl="137.18" xbr="246.39" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="303" keyframe="1" outside="0" occluded="0" xtl="175.85" ytl="137.18" xbr="246.15" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="304" keyframe="1" outside="0" occluded="0" xtl="175.59" ytl="137.18" xbr="245.89" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="305" keyframe="1" outside="0" occluded="0" xtl="175.31" ytl="137.18" xbr="245.61" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="306" keyframe="1" outside="0" occluded="0" xtl="175.01" ytl="137.18" xbr="245.31" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="307" keyframe="1" outside="0" occluded="0" xtl="174.69" ytl="137.18" xbr="244.99" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="308" keyframe="1" outside="0" occluded="0" xtl="174.36" ytl="137.18" xbr="244.66" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="309" keyframe="1" outside="0" occluded="0" xtl="174.01" ytl="137.18" xbr="244.31" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="310" keyframe="1" outside="0" occluded="0" xtl="173.65" ytl="137.18" xbr="243.95" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="311" keyframe="1" outside="0" occluded="0" xtl="173.28" ytl="137.18" xbr="243.58" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="312" keyframe="1" outside="0" occluded="0" xtl="172.91" ytl="137.18" xbr="243.21" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="313" keyframe="1" outside="0" occluded="0" xtl="172.52" ytl="137.18" xbr="242.82" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="314" keyframe="1" outside="0" occluded="0" xtl="172.14" ytl="137.18" xbr="242.44" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="315" keyframe="1" outside="0" occluded="0" xtl="171.75" ytl="137.18" xbr="242.05" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="316" keyframe="1" outside="0" occluded="0" xtl="171.36" ytl="137.18" xbr="241.66" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="317" keyframe="1" outside="0" occluded="0" xtl="170.97" ytl="137.18" xbr="241.27" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="318" keyframe="1" outside="0" occluded="0" xtl="170.59" ytl="137.18" xbr="240.89" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="319" keyframe="1" outside="0" occluded="0" xtl="170.22" ytl="137.18" xbr="240.52" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="320" keyframe="1" outside="0" occluded="0" xtl="169.85" ytl="137.18" xbr="240.15" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="321" keyframe="1" outside="0" occluded="0" xtl="169.49" ytl="137.18" xbr="239.79" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="322" keyframe="1" outside="0" occluded="0" xtl="169.14" ytl="137.18" xbr="239.44" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="323" keyframe="1" outside="0" occluded="0" xtl="168.81" ytl="137.18" xbr="239.11" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="324" keyframe="1" outside="0" occluded="0" xtl="168.49" ytl="137.18" xbr="238.79" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="325" keyframe="1" outside="0" occluded="0" xtl="168.19" ytl="137.18" xbr="238.49" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="326" keyframe="1" outside="0" occluded="0" xtl="167.91" ytl="137.18" xbr="238.21" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="327" keyframe="1" outside="0" occluded="0" xtl="167.65" ytl="137.18" xbr="237.95" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="328" keyframe="1" outside="0" occluded="0" xtl="167.41" ytl="137.18" xbr="237.71" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="329" keyframe="1" outside="0" occluded="0" xtl="167.20" ytl="137.18" xbr="237.50" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="330" keyframe="1" outside="0" occluded="0" xtl="167.00" ytl="137.18" xbr="237.30" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="331" keyframe="1" outside="0" occluded="0" xtl="166.84" ytl="137.18" xbr="237.14" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="332" keyframe="1" outside="0" occluded="0" xtl="166.70" ytl="137.18" xbr="237.00" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="333" keyframe="1" outside="0" occluded="0" xtl="166.58" ytl="137.18" xbr="236.88" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="334" keyframe="1" outside="0" occluded="0" xtl="166.50" ytl="137.18" xbr="236.80" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="335" keyframe="1" outside="0" occluded="0" xtl="166.44" ytl="137.18" xbr="236.74" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="336" keyframe="1" outside="0" occluded="0" xtl="166.41" ytl="137.18" xbr="236.71" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="337" keyframe="1" outside="0" occluded="0" xtl="166.41" ytl="137.18" xbr="236.71" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="338" keyframe="1" outside="0" occluded="0" xtl="166.44" ytl="137.18" xbr="236.74" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="339" keyframe="1" outside="0" occluded="0" xtl="166.50" ytl="137.18" xbr="236.80" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="340" keyframe="1" outside="0" occluded="0" xtl="166.59" ytl="137.18" xbr="236.89" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="341" keyframe="1" outside="0" occluded="0" xtl="166.71" ytl="137.18" xbr="237.01" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="342" keyframe="1" outside="0" occluded="0" xtl="166.85" ytl="137.18" xbr="237.15" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="343" keyframe="1" outside="0" occluded="0" xtl="167.03" ytl="137.18" xbr="237.33" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="344" keyframe="1" outside="0" occluded="0" xtl="167.23" ytl="137.18" xbr="237.53" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="345" keyframe="1" outside="0" occluded="0" xtl="167.45" ytl="137.18" xbr="237.75" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="346" keyframe="1" outside="0" occluded="0" xtl="167.71" ytl="137.18" xbr="238.01" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="347" keyframe="1" outside="0" occluded="0" xtl="167.98" ytl="137.18" xbr="238.28" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="348" keyframe="1" outside="0" occluded="0" xtl="168.28" ytl="137.18" xbr="238.58" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="349" keyframe="1" outside="0" occluded="0" xtl="168.60" ytl="137.18" xbr="238.90" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="350" keyframe="1" outside="0" occluded="0" xtl="168.94" ytl="137.18" xbr="239.24" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="351" keyframe="1" outside="0" occluded="0" xtl="169.30" ytl="137.18" xbr="239.60" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="352" keyframe="1" outside="0" occluded="0" xtl="169.68" ytl="137.18" xbr="239.98" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="353" keyframe="1" outside="0" occluded="0" xtl="170.07" ytl="137.18" xbr="240.37" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="354" keyframe="1" outside="0" occluded="0" xtl="170.48" ytl="137.18" xbr="240.78" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="355" keyframe="1" outside="0" occluded="0" xtl="170.90" ytl="137.18" xbr="241.20" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="356" keyframe="1" outside="0" occluded="0" xtl="171.33" ytl="137.18" xbr="241.63" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="357" keyframe="1" outside="0" occluded="0" xtl="171.76" ytl="137.18" xbr="242.06" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="358" keyframe="1" outside="0" occluded="0" xtl="172.21" ytl="137.18" xbr="242.51" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="359" keyframe="1" outside="0" occluded="0" xtl="172.65" ytl="137.18" xbr="242.95" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="360" keyframe="1" outside="0" occluded="0" xtl="173.10" ytl="137.18" xbr="243.40" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="361" keyframe="1" outside="0" occluded="0" xtl="173.55" ytl="137.18" xbr="243.85" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="362" keyframe="1" outside="0" occluded="0" xtl="174.00" ytl="137.18" xbr="244.30" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="363" keyframe="1" outside="0" occluded="0" xtl="174.44" ytl="137.18" xbr="244.74" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="364" keyframe="1" outside="0" occluded="0" xtl="174.88" ytl="137.18" xbr="245.18" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="365" keyframe="1" outside="0" occluded="0" xtl="175.30" ytl="137.18" xbr="245.60" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="366" keyframe="1" outside="0" occluded="0" xtl="175.72" ytl="137.18" xbr="246.02" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="367" keyframe="1" outside="0" occluded="0" xtl="176.13" ytl="137.18" xbr="246.43" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="368" keyframe="1" outside="0" occluded="0" xtl="176.52" ytl="137.18" xbr="246.82" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="369" keyframe="1" outside="0" occluded="0" xtl="176.90" ytl="137.18" xbr="247.20" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="370" keyframe="1" outside="0" occluded="0" xtl="177.26" ytl="137.18" xbr="247.56" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="371" keyframe="1" outside="0" occluded="0" xtl="177.60" ytl="137.18" xbr="247.90" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="372" keyframe="1" outside="0" occluded="0" xtl="177.92" ytl="137.18" xbr="248.22" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="373" keyframe="1" outside="0" occluded="0" xtl="178.22" ytl="137.18" xbr="248.52" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="374" keyframe="1" outside="0" occluded="0" xtl="178.50" ytl="137.18" xbr="248.80" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="375" keyframe="1" outside="0" occluded="0" xtl="178.75" ytl="137.18" xbr="249.05" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="376" keyframe="1" outside="0" occluded="0" xtl="178.98" ytl="137.18" xbr="249.28" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="377" keyframe="1" outside="0" occluded="0" xtl="179.18" ytl="137.18" xbr="249.48" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="378" keyframe="1" outside="0" occluded="0" xtl="179.35" ytl="137.18" xbr="249.65" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="379" keyframe="1" outside="0" occluded="0" xtl="179.49" ytl="137.18" xbr="249.79" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="380" keyframe="1" outside="0" occluded="0" xtl="179.61" ytl="137.18" xbr="249.91" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="381" keyframe="1" outside="0" occluded="0" xtl="179.70" ytl="137.18" xbr="250.00" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="382" keyframe="1" outside="0" occluded="0" xtl="179.76" ytl="137.18" xbr="250.06" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="383" keyframe="1" outside="0" occluded="0" xtl="179.79" ytl="137.18" xbr="250.09" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="384" keyframe="1" outside="0" occluded="0" xtl="179.79" ytl="137.18" xbr="250.09" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="385" keyframe="1" outside="0" occluded="0" xtl="179.76" ytl="137.18" xbr="250.06" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="386" keyframe="1" outside="0" occluded="0" xtl="179.70" ytl="137.18" xbr="250.00" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="387" keyframe="1" outside="0" occluded="0" xtl="179.62" ytl="137.18" xbr="249.92" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="388" keyframe="1" outside="0" occluded="0" xtl="179.51" ytl="137.18" xbr="249.81" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="389" keyframe="1" outside="0" occluded="0" xtl="179.37" ytl="137.18" xbr="249.67" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="390" keyframe="1" outside="0" occluded="0" xtl="179.20" ytl="137.18" xbr="249.50" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="391" keyframe="1" outside="0" occluded="0" xtl="179.01" ytl="137.18" xbr="249.31" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="392" keyframe="1" outside="0" occluded="0" xtl="178.79" ytl="137.18" xbr="249.09" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="393" keyframe="1" outside="0" occluded="0" xtl="178.55" ytl="137.18" xbr="248.85" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="394" keyframe="1" outside="0" occluded="0" xtl="178.29" ytl="137.18" xbr="248.59" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="395" keyframe="1" outside="0" occluded="0" xtl="178.01" ytl="137.18" xbr="248.31" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="396" keyframe="1" outside="0" occluded="0" xtl="177.71" ytl="137.18" xbr="248.01" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="397" keyframe="1" outside="0" occluded="0" xtl="177.39" ytl="137.18" xbr="247.69" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="398" keyframe="1" outside="0" occluded="0" xtl="177.06" ytl="137.18" xbr="247.36" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="399" keyframe="1" outside="0" occluded="0" xtl="176.71" ytl="137.18" xbr="247.01" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="400" keyframe="1" outside="0" occluded="0" xtl="176.36" ytl="137.18" xbr="246.66" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="401" keyframe="1" outside="0" occluded="0" xtl="175.99" ytl="137.18" xbr="246.29" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="402" keyframe="1" outside="0" occluded="0" xtl="175.61" ytl="137.18" xbr="245.91" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="403" keyframe="1" outside="0" occluded="0" xtl="175.23" ytl="137.18" xbr="245.53" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="404" keyframe="1" outside="0" occluded="0" xtl="174.84" ytl="137.18" xbr="245.14" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="405" keyframe="1" outside="0" occluded="0" xtl="174.45" ytl="137.18" xbr="244.75" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="406" keyframe="1" outside="0" occluded="0" xtl="174.07" ytl="137.18" xbr="244.37" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="407" keyframe="1" outside="0" occluded="0" xtl="173.68" ytl="137.18" xbr="243.98" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="408" keyframe="1" outside="0" occluded="0" xtl="173.30" ytl="137.18" xbr="243.60" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="409" keyframe="1" outside="0" occluded="0" xtl="172.92" ytl="137.18" xbr="243.22" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="410" keyframe="1" outside="0" occluded="0" xtl="172.55" ytl="137.18" xbr="242.85" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="411" keyframe="1" outside="0" occluded="0" xtl="172.19" ytl="137.18" xbr="242.49" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="412" keyframe="1" outside="0" occluded="0" xtl="171.85" ytl="137.18" xbr="242.15" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="413" keyframe="1" outside="0" occluded="0" xtl="171.52" ytl="137.18" xbr="241.82" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="414" keyframe="1" outside="0" occluded="0" xtl="171.20" ytl="137.18" xbr="241.50" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="415" keyframe="1" outside="0" occluded="0" xtl="170.90" ytl="137.18" xbr="241.20" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="416" keyframe="1" outside="0" occluded="0" xtl="170.62" ytl="137.18" xbr="240.92" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="417" keyframe="1" outside="0" occluded="0" xtl="170.36" ytl="137.18" xbr="240.66" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="418" keyframe="1" outside="0" occluded="0" xtl="170.12" ytl="137.18" xbr="240.42" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="419" keyframe="1" outside="0" occluded="0" xtl="169.90" ytl="137.18" xbr="240.20" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="420" keyframe="1" outside="0" occluded="0" xtl="169.71" ytl="137.18" xbr="240.01" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="421" keyframe="1" outside="0" occluded="0" xtl="169.54" ytl="137.18" xbr="239.84" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="422" keyframe="1" outside="0" occluded="0" xtl="169.40" ytl="137.18" xbr="239.70" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="423" keyframe="1" outside="0" occluded="0" xtl="169.29" ytl="137.18" xbr="239.59" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="424" keyframe="1" outside="0" occluded="0" xtl="169.20" ytl="137.18" xbr="239.50" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="425" keyframe="1" outside="0" occluded="0" xtl="169.15" ytl="137.18" xbr="239.45" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="426" keyframe="1" outside="0" occluded="0" xtl="169.12" ytl="137.18" xbr="239.42" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="427" keyframe="1" outside="0" occluded="0" xtl="169.12" ytl="137.18" xbr="239.42" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="428" keyframe="1" outside="0" occluded="0" xtl="169.15" ytl="137.18" xbr="239.45" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="429" keyframe="1" outside="0" occluded="0" xtl="169.21" ytl="137.18" xbr="239.51" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="430" keyframe="1" outside="0" occluded="0" xtl="169.30" ytl="137.18" xbr="239.60" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="431" keyframe="1" outside="0" occluded="0" xtl="169.41" ytl="137.18" xbr="239.71" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="432" keyframe="1" outside="0" occluded="0" xtl="169.56" ytl="137.18" xbr="239.86" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="433" keyframe="1" outside="0" occluded="0" xtl="169.73" ytl="137.18" xbr="240.03" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="434" keyframe="1" outside="0" occluded="0" xtl="169.93" ytl="137.18" xbr="240.23" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="435" keyframe="1" outside="0" occluded="0" xtl="170.16" ytl="137.18" xbr="240.46" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="436" keyframe="1" outside="0" occluded="0" xtl="170.41" ytl="137.18" xbr="240.71" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="437" keyframe="1" outside="0" occluded="0" xtl="170.69" ytl="137.18" xbr="240.99" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="438" keyframe="1" outside="0" occluded="0" xtl="170.99" ytl="137.18" xbr="241.29" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="439" keyframe="1" outside="0" occluded="0" xtl="171.31" ytl="137.18" xbr="241.61" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="440" keyframe="1" outside="0" occluded="0" xtl="171.65" ytl="137.18" xbr="241.95" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="441" keyframe="1" outside="0" occluded="0" xtl="172.01" ytl="137.18" xbr="242.31" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="442" keyframe="1" outside="0" occluded="0" xtl="172.39" ytl="137.18" xbr="242.69" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="443" keyframe="1" outside="0" occluded="0" xtl="172.78" ytl="137.18" xbr="243.08" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="444" keyframe="1" outside="0" occluded="0" xtl="173.19" ytl="137.18" xbr="243.49" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="445" keyframe="1" outside="0" occluded="0" xtl="173.60" ytl="137.18" xbr="243.90" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="446" keyframe="1" outside="0" occluded="0" xtl="174.03" ytl="137.18" xbr="244.33" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="447" keyframe="1" outside="0" occluded="0" xtl="174.47" ytl="137.18" xbr="244.77" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="448" keyframe="1" outside="0" occluded="0" xtl="174.91" ytl="137.18" xbr="245.21" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="449" keyframe="1" outside="0" occluded="0" xtl="175.36" ytl="137.18" xbr="245.66" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="450" keyframe="1" outside="0" occluded="0" xtl="175.81" ytl="137.18" xbr="246.11" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="451" keyframe="1" outside="0" occluded="0" xtl="176.26" ytl="137.18" xbr="246.56" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="452" keyframe="1" outside="0" occluded="0" xtl="176.70" ytl="137.18" xbr="247.00" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="453" keyframe="1" outside="0" occluded="0" xtl="177.14" ytl="137.18" xbr="247.44" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="454" keyframe="1" outside="0" occluded="0" xtl="177.58" ytl="137.18" xbr="247.88" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="455" keyframe="1" outside="0" occluded="0" xtl="178.01" ytl="137.18" xbr="248.31" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="456" keyframe="1" outside="0" occluded="0" xtl="178.43" ytl="137.18" xbr="248.73" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="457" keyframe="1" outside="0" occluded="0" xtl="178.83" ytl="137.18" xbr="249.13" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="458" keyframe="1" outside="0" occluded="0" xtl="179.23" ytl="137.18" xbr="249.53" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="459" keyframe="1" outside="0" occluded="0" xtl="179.60" ytl="137.18" xbr="249.90" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="460" keyframe="1" outside="0" occluded="0" xtl="179.96" ytl="137.18" xbr="250.26" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="461" keyframe="1" outside="0" occluded="0" xtl="180.31" ytl="137.18" xbr="250.61" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="462" keyframe="1" outside="0" occluded="0" xtl="180.63" ytl="137.18" xbr="250.93" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="463" keyframe="1" outside="0" occluded="0" xtl="180.93" ytl="137.18" xbr="251.23" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="464" keyframe="1" outside="0" occluded="0" xtl="181.20" ytl="137.18" xbr="251.50" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="465" keyframe="1" outside="0" occluded="0" xtl="181.45" ytl="137.18" xbr="251.75" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="466" keyframe="1" outside="0" occluded="0" xtl="181.68" ytl="137.18" xbr="251.98" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="467" keyframe="1" outside="0" occluded="0" xtl="181.88" ytl="137.18" xbr="252.18" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="468" keyframe="1" outside="0" occluded="0" xtl="182.05" ytl="137.18" xbr="252.35" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="469" keyframe="1" outside="0" occluded="0" xtl="182.20" ytl="137.18" xbr="252.50" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="470" keyframe="1" outside="0" occluded="0" xtl="182.32" ytl="137.18" xbr="252.62" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="471" keyframe="1" outside="0" occluded="0" xtl="182.41" ytl="137.18" xbr="252.71" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="472" keyframe="1" outside="0" occluded="0" xtl="182.46" ytl="137.18" xbr="252.76" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="473" keyframe="1" outside="0" occluded="0" xtl="182.49" ytl="137.18" xbr="252.79" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="474" keyframe="1" outside="0" occluded="0" xtl="182.50" ytl="137.18" xbr="252.80" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="475" keyframe="1" outside="0" occluded="0" xtl="182.47" ytl="137.18" xbr="252.77" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="476" keyframe="1" outside="0" occluded="0" xtl="182.41" ytl="137.18" xbr="252.71" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="477" keyframe="1" outside="0" occluded="0" xtl="182.33" ytl="137.18" xbr="252.63" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="478" keyframe="1" outside="0" occluded="0" xtl="182.21" ytl="137.18" xbr="252.51" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="479" keyframe="1" outside="0" occluded="0" xtl="182.07" ytl="137.18" xbr="252.37" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="480" keyframe="1" outside="0" occluded="0" xtl="181.91" ytl="137.18" xbr="252.21" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="481" keyframe="1" outside="0" occluded="0" xtl="181.71" ytl="137.18" xbr="252.01" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="482" keyframe="1" outside="0" occluded="0" xtl="181.50" ytl="137.18" xbr="251.80" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="483" keyframe="1" outside="0" occluded="0" xtl="181.26" ytl="137.18" xbr="251.56" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="484" keyframe="1" outside="0" occluded="0" xtl="181.00" ytl="137.18" xbr="251.30" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="485" keyframe="1" outside="0" occluded="0" xtl="180.72" ytl="137.18" xbr="251.02" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="486" keyframe="1" outside="0" occluded="0" xtl="180.42" ytl="137.18" xbr="250.72" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="487" keyframe="1" outside="0" occluded="0" xtl="180.10" ytl="137.18" xbr="250.40" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="488" keyframe="1" outside="0" occluded="0" xtl="179.77" ytl="137.18" xbr="250.07" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="489" keyframe="1" outside="0" occluded="0" xtl="179.42" ytl="137.18" xbr="249.72" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="490" keyframe="1" outside="0" occluded="0" xtl="179.06" ytl="137.18" xbr="249.36" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="491" keyframe="1" outside="0" occluded="0" xtl="178.69" ytl="137.18" xbr="248.99" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="492" keyframe="1" outside="0" occluded="0" xtl="178.32" ytl="137.18" xbr="248.62" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="493" keyframe="1" outside="0" occluded="0" xtl="177.93" ytl="137.18" xbr="248.23" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="494" keyframe="1" outside="0" occluded="0" xtl="177.55" ytl="137.18" xbr="247.85" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="495" keyframe="1" outside="0" occluded="0" xtl="177.16" ytl="137.18" xbr="247.46" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="496" keyframe="1" outside="0" occluded="0" xtl="176.77" ytl="137.18" xbr="247.07" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="497" keyframe="1" outside="0" occluded="0" xtl="176.38" ytl="137.18" xbr="246.68" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="498" keyframe="1" outside="0" occluded="0" xtl="176.00" ytl="137.18" xbr="246.30" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
    <box frame="499" keyframe="1" outside="0" occluded="0" xtl="175.63" ytl="137.18" xbr="245.93" ybr="225.98" z_order="0">
      <attribute name="person_id">1</attribute>
    </box>
  </track>
  <track id="2" label="body" source="manual" group_id="2">
    <box frame="0" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="1" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="2" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="3" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="4" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="5" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="6" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="7" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="8" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="9" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="10" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="11" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="12" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="13" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="14" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="15" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="16" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="17" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="18" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="19" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="20" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="21" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="22" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="23" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="24" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="25" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="26" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="27" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="28" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="29" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="30" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="31" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="32" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="33" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="34" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="35" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="36" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="37" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="38" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="39" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="40" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="41" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="42" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="43" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="44" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="45" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="46" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="47" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="48" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="49" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="50" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="51" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="52" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="53" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="54" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="55" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="56" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="57" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="58" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="59" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="60" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="61" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="62" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="63" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="64" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="65" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="66" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="67" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="68" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="69" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="70" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="71" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="72" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="73" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="74" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="75" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="76" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="77" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="78" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="79" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="80" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="81" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="82" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="83" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="84" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="85" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="86" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="87" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="88" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="89" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="90" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="91" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="92" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="93" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="94" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="95" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="96" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="97" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="98" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="99" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="100" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="101" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="102" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="103" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="104" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="105" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="106" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="107" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="108" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="109" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="110" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="111" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="112" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="113" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="114" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="115" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="116" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="117" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="118" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="119" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="120" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="121" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="122" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="123" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="124" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="125" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="126" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="127" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="128" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="129" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="130" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="131" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="132" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="133" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="134" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="135" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="136" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="137" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="138" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="139" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="140" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="141" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="142" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="143" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="144" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="145" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="146" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="147" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="148" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="149" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="150" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="151" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="152" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="153" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="154" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="155" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="156" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="157" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="158" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="159" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="160" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="161" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="162" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="163" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="164" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="165" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="166" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="167" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="168" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="169" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="170" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="171" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="172" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="173" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="174" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="175" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="176" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="177" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="178" keyframe="1" outside="0" occluded="1" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="179" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="180" keyframe="1" outside="0" occluded="0" xtl="302.00" ytl="114.80" xbr="548.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="181" keyframe="1" outside="0" occluded="0" xtl="307.82" ytl="114.80" xbr="554.22" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="182" keyframe="1" outside="0" occluded="0" xtl="313.64" ytl="114.80" xbr="560.04" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="183" keyframe="1" outside="0" occluded="0" xtl="319.45" ytl="114.80" xbr="565.85" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="184" keyframe="1" outside="0" occluded="0" xtl="325.27" ytl="114.80" xbr="571.67" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="185" keyframe="1" outside="0" occluded="0" xtl="331.09" ytl="114.80" xbr="577.49" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="186" keyframe="1" outside="0" occluded="0" xtl="336.91" ytl="114.80" xbr="583.31" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="187" keyframe="1" outside="0" occluded="0" xtl="342.73" ytl="114.80" xbr="589.13" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="188" keyframe="1" outside="0" occluded="0" xtl="348.55" ytl="114.80" xbr="594.95" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="189" keyframe="1" outside="0" occluded="0" xtl="354.36" ytl="114.80" xbr="600.76" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="190" keyframe="1" outside="0" occluded="0" xtl="360.18" ytl="114.80" xbr="606.58" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="191" keyframe="1" outside="0" occluded="0" xtl="366.00" ytl="114.80" xbr="612.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="192" keyframe="1" outside="0" occluded="0" xtl="371.82" ytl="114.80" xbr="618.22" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="193" keyframe="1" outside="0" occluded="0" xtl="377.64" ytl="114.80" xbr="624.04" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="194" keyframe="1" outside="0" occluded="0" xtl="383.45" ytl="114.80" xbr="629.85" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="195" keyframe="1" outside="0" occluded="0" xtl="389.27" ytl="114.80" xbr="635.67" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="196" keyframe="1" outside="0" occluded="0" xtl="395.09" ytl="114.80" xbr="641.49" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="197" keyframe="1" outside="0" occluded="0" xtl="400.91" ytl="114.80" xbr="647.31" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="198" keyframe="1" outside="0" occluded="0" xtl="406.73" ytl="114.80" xbr="653.13" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="199" keyframe="1" outside="0" occluded="0" xtl="412.55" ytl="114.80" xbr="658.95" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="200" keyframe="1" outside="0" occluded="0" xtl="418.36" ytl="114.80" xbr="664.76" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="201" keyframe="1" outside="0" occluded="0" xtl="424.18" ytl="114.80" xbr="670.58" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="202" keyframe="1" outside="0" occluded="0" xtl="430.00" ytl="114.80" xbr="676.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="203" keyframe="1" outside="0" occluded="0" xtl="435.82" ytl="114.80" xbr="682.22" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="204" keyframe="1" outside="0" occluded="0" xtl="441.64" ytl="114.80" xbr="688.04" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="205" keyframe="1" outside="0" occluded="0" xtl="447.45" ytl="114.80" xbr="693.85" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="206" keyframe="1" outside="0" occluded="0" xtl="453.27" ytl="114.80" xbr="699.67" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="207" keyframe="1" outside="0" occluded="0" xtl="459.09" ytl="114.80" xbr="705.49" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="208" keyframe="1" outside="0" occluded="0" xtl="464.91" ytl="114.80" xbr="711.31" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="209" keyframe="1" outside="0" occluded="0" xtl="470.73" ytl="114.80" xbr="717.13" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="210" keyframe="1" outside="0" occluded="0" xtl="476.55" ytl="114.80" xbr="722.95" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="211" keyframe="1" outside="0" occluded="0" xtl="482.36" ytl="114.80" xbr="728.76" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="212" keyframe="1" outside="0" occluded="0" xtl="488.18" ytl="114.80" xbr="734.58" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="213" keyframe="1" outside="0" occluded="0" xtl="494.00" ytl="114.80" xbr="740.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="214" keyframe="1" outside="0" occluded="0" xtl="499.82" ytl="114.80" xbr="746.22" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="215" keyframe="1" outside="0" occluded="0" xtl="505.64" ytl="114.80" xbr="752.04" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="216" keyframe="1" outside="0" occluded="0" xtl="511.45" ytl="114.80" xbr="757.85" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="217" keyframe="1" outside="0" occluded="0" xtl="517.27" ytl="114.80" xbr="763.67" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="218" keyframe="1" outside="0" occluded="0" xtl="523.09" ytl="114.80" xbr="769.49" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="219" keyframe="1" outside="0" occluded="0" xtl="528.91" ytl="114.80" xbr="775.31" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="220" keyframe="1" outside="0" occluded="0" xtl="534.73" ytl="114.80" xbr="781.13" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="221" keyframe="1" outside="0" occluded="0" xtl="540.55" ytl="114.80" xbr="786.95" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="222" keyframe="1" outside="0" occluded="0" xtl="546.36" ytl="114.80" xbr="792.76" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="223" keyframe="1" outside="0" occluded="0" xtl="552.18" ytl="114.80" xbr="798.58" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="224" keyframe="1" outside="0" occluded="0" xtl="558.00" ytl="114.80" xbr="804.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="225" keyframe="1" outside="0" occluded="0" xtl="563.82" ytl="114.80" xbr="810.22" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="226" keyframe="1" outside="0" occluded="0" xtl="569.64" ytl="114.80" xbr="816.04" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="227" keyframe="1" outside="0" occluded="0" xtl="575.45" ytl="114.80" xbr="821.85" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="228" keyframe="1" outside="0" occluded="0" xtl="581.27" ytl="114.80" xbr="827.67" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="229" keyframe="1" outside="0" occluded="0" xtl="587.09" ytl="114.80" xbr="833.49" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="230" keyframe="1" outside="0" occluded="0" xtl="592.91" ytl="114.80" xbr="839.31" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="231" keyframe="1" outside="0" occluded="0" xtl="598.73" ytl="114.80" xbr="845.13" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="232" keyframe="1" outside="0" occluded="0" xtl="604.55" ytl="114.80" xbr="850.95" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="233" keyframe="1" outside="0" occluded="0" xtl="610.36" ytl="114.80" xbr="856.76" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="234" keyframe="1" outside="0" occluded="0" xtl="616.18" ytl="114.80" xbr="862.58" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="235" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="236" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="237" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="238" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="239" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="240" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="241" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="242" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="243" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="244" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="245" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="246" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="247" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="248" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="249" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="250" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="251" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="252" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="253" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="254" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="255" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="256" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="257" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="258" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="259" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="260" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="261" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="262" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="263" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="264" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="265" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="266" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="267" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="268" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="269" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="270" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="271" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="272" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="273" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="274" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="275" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="276" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="277" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="278" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="279" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="280" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="281" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="282" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="283" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="284" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="285" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="286" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="287" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="288" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="289" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="290" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="291" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="292" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="293" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="294" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="295" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="296" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="297" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="298" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="299" keyframe="1" outside="0" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="300" keyframe="1" outside="1" occluded="0" xtl="622.00" ytl="114.80" xbr="868.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="313" keyframe="1" outside="0" occluded="0" xtl="638.33" ytl="114.80" xbr="884.73" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="314" keyframe="1" outside="0" occluded="0" xtl="632.69" ytl="114.80" xbr="879.09" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="315" keyframe="1" outside="0" occluded="0" xtl="627.05" ytl="114.80" xbr="873.45" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="316" keyframe="1" outside="0" occluded="0" xtl="621.42" ytl="114.80" xbr="867.82" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="317" keyframe="1" outside="0" occluded="0" xtl="615.78" ytl="114.80" xbr="862.18" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="318" keyframe="1" outside="0" occluded="0" xtl="610.15" ytl="114.80" xbr="856.55" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="319" keyframe="1" outside="0" occluded="0" xtl="604.51" ytl="114.80" xbr="850.91" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="320" keyframe="1" outside="0" occluded="0" xtl="598.87" ytl="114.80" xbr="845.27" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="321" keyframe="1" outside="0" occluded="0" xtl="593.24" ytl="114.80" xbr="839.64" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="322" keyframe="1" outside="0" occluded="0" xtl="587.60" ytl="114.80" xbr="834.00" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="323" keyframe="1" outside="0" occluded="0" xtl="581.96" ytl="114.80" xbr="828.36" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="324" keyframe="1" outside="0" occluded="0" xtl="576.33" ytl="114.80" xbr="822.73" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="325" keyframe="1" outside="0" occluded="0" xtl="570.69" ytl="114.80" xbr="817.09" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="326" keyframe="1" outside="0" occluded="0" xtl="565.05" ytl="114.80" xbr="811.45" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="327" keyframe="1" outside="0" occluded="0" xtl="559.42" ytl="114.80" xbr="805.82" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="328" keyframe="1" outside="0" occluded="0" xtl="553.78" ytl="114.80" xbr="800.18" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="329" keyframe="1" outside="0" occluded="0" xtl="548.15" ytl="114.80" xbr="794.55" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="330" keyframe="1" outside="0" occluded="0" xtl="542.51" ytl="114.80" xbr="788.91" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="331" keyframe="1" outside="0" occluded="0" xtl="536.87" ytl="114.80" xbr="783.27" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="332" keyframe="1" outside="0" occluded="0" xtl="531.24" ytl="114.80" xbr="777.64" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="333" keyframe="1" outside="0" occluded="0" xtl="525.60" ytl="114.80" xbr="772.00" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="334" keyframe="1" outside="0" occluded="0" xtl="519.96" ytl="114.80" xbr="766.36" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="335" keyframe="1" outside="0" occluded="0" xtl="514.33" ytl="114.80" xbr="760.73" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="336" keyframe="1" outside="0" occluded="0" xtl="508.69" ytl="114.80" xbr="755.09" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="337" keyframe="1" outside="0" occluded="0" xtl="503.05" ytl="114.80" xbr="749.45" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="338" keyframe="1" outside="0" occluded="0" xtl="497.42" ytl="114.80" xbr="743.82" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="339" keyframe="1" outside="0" occluded="0" xtl="491.78" ytl="114.80" xbr="738.18" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="340" keyframe="1" outside="0" occluded="0" xtl="486.15" ytl="114.80" xbr="732.55" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="341" keyframe="1" outside="0" occluded="0" xtl="480.51" ytl="114.80" xbr="726.91" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="342" keyframe="1" outside="0" occluded="0" xtl="474.87" ytl="114.80" xbr="721.27" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="343" keyframe="1" outside="0" occluded="0" xtl="469.24" ytl="114.80" xbr="715.64" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="344" keyframe="1" outside="0" occluded="0" xtl="463.60" ytl="114.80" xbr="710.00" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="345" keyframe="1" outside="0" occluded="0" xtl="457.96" ytl="114.80" xbr="704.36" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="346" keyframe="1" outside="0" occluded="0" xtl="452.33" ytl="114.80" xbr="698.73" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="347" keyframe="1" outside="0" occluded="0" xtl="446.69" ytl="114.80" xbr="693.09" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="348" keyframe="1" outside="0" occluded="0" xtl="441.05" ytl="114.80" xbr="687.45" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="349" keyframe="1" outside="0" occluded="0" xtl="435.42" ytl="114.80" xbr="681.82" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="350" keyframe="1" outside="0" occluded="0" xtl="429.78" ytl="114.80" xbr="676.18" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="351" keyframe="1" outside="0" occluded="0" xtl="424.15" ytl="114.80" xbr="670.55" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="352" keyframe="1" outside="0" occluded="0" xtl="418.51" ytl="114.80" xbr="664.91" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="353" keyframe="1" outside="0" occluded="0" xtl="412.87" ytl="114.80" xbr="659.27" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="354" keyframe="1" outside="0" occluded="0" xtl="407.24" ytl="114.80" xbr="653.64" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="355" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="356" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="357" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="358" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="359" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="360" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="361" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="362" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="363" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="364" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="365" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="366" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="367" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="368" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="369" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="370" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="371" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="372" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="373" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="374" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="375" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="376" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="377" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="378" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="379" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="380" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="381" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="382" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="383" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="384" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="385" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="386" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="387" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="388" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="389" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="390" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="391" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="392" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="393" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="394" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="395" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="396" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="397" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="398" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="399" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="400" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="401" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="402" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="403" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="404" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="405" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="406" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="407" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="408" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="409" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="410" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="411" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="412" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="413" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="414" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="415" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="416" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="417" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="418" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="419" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="420" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="421" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="422" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="423" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="424" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="425" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="426" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="427" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="428" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="429" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="430" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="431" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="432" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="433" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="434" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="435" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="436" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="437" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="438" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="439" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="440" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="441" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="442" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="443" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="444" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="445" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="446" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="447" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="448" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="449" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="450" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="451" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="452" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="453" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="454" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="455" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="456" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="457" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="458" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="459" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="460" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="461" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="462" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="463" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="464" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="465" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="466" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="467" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="468" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="469" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="470" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="471" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="472" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="473" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="474" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="475" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="476" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="477" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="478" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="479" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="480" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="481" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="482" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="483" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="484" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="485" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="486" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="487" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="488" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="489" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="490" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="491" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="492" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="493" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="494" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="495" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="496" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="497" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="498" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="499" keyframe="1" outside="0" occluded="0" xtl="312.00" ytl="114.80" xbr="558.40" ybr="463.40" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
  </track>
  <track id="3" label="face" source="manual" group_id="2">
    <box frame="0" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="1" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="2" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="3" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="4" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="5" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="6" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="7" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="8" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="9" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="10" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="11" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="12" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="13" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="14" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="15" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="16" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="17" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="18" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="19" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="20" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="21" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="22" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="23" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="24" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="25" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="26" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="27" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="28" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="29" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="30" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="31" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="32" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="33" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="34" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="35" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="36" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="37" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="38" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="39" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="40" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="41" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="42" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="43" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="44" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="45" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="46" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="47" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="48" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="49" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="50" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="51" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="52" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="53" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="54" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="55" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="56" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="57" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="58" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="59" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="60" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="61" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="62" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="63" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="64" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="65" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="66" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="67" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="68" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="69" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="70" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="71" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="72" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="73" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="74" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="75" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="76" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="77" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="78" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="79" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="80" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="81" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="82" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="83" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="84" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="85" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="86" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="87" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="88" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="89" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="90" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="91" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="92" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="93" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="94" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="95" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="96" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="97" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="98" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="99" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="100" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="101" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="102" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="103" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="104" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="105" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="106" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="107" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="108" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="109" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="110" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="111" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="112" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="113" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="114" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="115" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="116" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="117" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="118" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="119" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="120" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="121" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="122" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="123" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="124" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="125" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="126" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="127" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="128" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="129" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="130" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="131" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="132" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="133" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="134" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="135" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="136" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="137" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="138" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="139" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="140" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="141" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="142" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="143" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="144" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="145" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="146" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="147" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="148" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="149" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="150" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="151" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="152" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="153" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="154" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="155" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="156" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="157" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="158" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="159" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="160" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="161" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="162" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="163" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="164" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="165" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="166" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="167" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="168" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="169" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="170" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="171" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="172" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="173" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="174" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="175" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="176" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="177" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="178" keyframe="1" outside="0" occluded="1" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="179" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="180" keyframe="1" outside="0" occluded="0" xtl="415.40" ytl="144.90" xbr="481.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="181" keyframe="1" outside="0" occluded="0" xtl="421.22" ytl="144.90" xbr="487.72" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="182" keyframe="1" outside="0" occluded="0" xtl="427.04" ytl="144.90" xbr="493.54" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="183" keyframe="1" outside="0" occluded="0" xtl="432.85" ytl="144.90" xbr="499.35" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="184" keyframe="1" outside="0" occluded="0" xtl="438.67" ytl="144.90" xbr="505.17" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="185" keyframe="1" outside="0" occluded="0" xtl="444.49" ytl="144.90" xbr="510.99" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="186" keyframe="1" outside="0" occluded="0" xtl="450.31" ytl="144.90" xbr="516.81" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="187" keyframe="1" outside="0" occluded="0" xtl="456.13" ytl="144.90" xbr="522.63" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="188" keyframe="1" outside="0" occluded="0" xtl="461.95" ytl="144.90" xbr="528.45" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="189" keyframe="1" outside="0" occluded="0" xtl="467.76" ytl="144.90" xbr="534.26" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="190" keyframe="1" outside="0" occluded="0" xtl="473.58" ytl="144.90" xbr="540.08" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="191" keyframe="1" outside="0" occluded="0" xtl="479.40" ytl="144.90" xbr="545.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="192" keyframe="1" outside="0" occluded="0" xtl="485.22" ytl="144.90" xbr="551.72" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="193" keyframe="1" outside="0" occluded="0" xtl="491.04" ytl="144.90" xbr="557.54" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="194" keyframe="1" outside="0" occluded="0" xtl="496.85" ytl="144.90" xbr="563.35" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="195" keyframe="1" outside="0" occluded="0" xtl="502.67" ytl="144.90" xbr="569.17" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="196" keyframe="1" outside="0" occluded="0" xtl="508.49" ytl="144.90" xbr="574.99" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="197" keyframe="1" outside="0" occluded="0" xtl="514.31" ytl="144.90" xbr="580.81" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="198" keyframe="1" outside="0" occluded="0" xtl="520.13" ytl="144.90" xbr="586.63" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="199" keyframe="1" outside="0" occluded="0" xtl="525.95" ytl="144.90" xbr="592.45" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="200" keyframe="1" outside="0" occluded="0" xtl="531.76" ytl="144.90" xbr="598.26" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="201" keyframe="1" outside="0" occluded="0" xtl="537.58" ytl="144.90" xbr="604.08" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="202" keyframe="1" outside="0" occluded="0" xtl="543.40" ytl="144.90" xbr="609.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="203" keyframe="1" outside="0" occluded="0" xtl="549.22" ytl="144.90" xbr="615.72" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="204" keyframe="1" outside="0" occluded="0" xtl="555.04" ytl="144.90" xbr="621.54" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="205" keyframe="1" outside="0" occluded="0" xtl="560.85" ytl="144.90" xbr="627.35" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="206" keyframe="1" outside="0" occluded="0" xtl="566.67" ytl="144.90" xbr="633.17" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="207" keyframe="1" outside="0" occluded="0" xtl="572.49" ytl="144.90" xbr="638.99" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="208" keyframe="1" outside="0" occluded="0" xtl="578.31" ytl="144.90" xbr="644.81" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="209" keyframe="1" outside="0" occluded="0" xtl="584.13" ytl="144.90" xbr="650.63" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="210" keyframe="1" outside="0" occluded="0" xtl="589.95" ytl="144.90" xbr="656.45" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="211" keyframe="1" outside="0" occluded="0" xtl="595.76" ytl="144.90" xbr="662.26" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="212" keyframe="1" outside="0" occluded="0" xtl="601.58" ytl="144.90" xbr="668.08" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="213" keyframe="1" outside="0" occluded="0" xtl="607.40" ytl="144.90" xbr="673.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="214" keyframe="1" outside="0" occluded="0" xtl="613.22" ytl="144.90" xbr="679.72" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="215" keyframe="1" outside="0" occluded="0" xtl="619.04" ytl="144.90" xbr="685.54" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="216" keyframe="1" outside="0" occluded="0" xtl="624.85" ytl="144.90" xbr="691.35" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="217" keyframe="1" outside="0" occluded="0" xtl="630.67" ytl="144.90" xbr="697.17" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="218" keyframe="1" outside="0" occluded="0" xtl="636.49" ytl="144.90" xbr="702.99" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="219" keyframe="1" outside="1" occluded="0" xtl="636.49" ytl="144.90" xbr="702.99" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="325" keyframe="1" outside="0" occluded="0" xtl="637.19" ytl="144.90" xbr="703.69" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="326" keyframe="1" outside="0" occluded="0" xtl="631.55" ytl="144.90" xbr="698.05" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="327" keyframe="1" outside="0" occluded="0" xtl="625.92" ytl="144.90" xbr="692.42" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="328" keyframe="1" outside="0" occluded="0" xtl="620.28" ytl="144.90" xbr="686.78" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="329" keyframe="1" outside="0" occluded="0" xtl="614.65" ytl="144.90" xbr="681.15" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="330" keyframe="1" outside="0" occluded="0" xtl="609.01" ytl="144.90" xbr="675.51" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="331" keyframe="1" outside="0" occluded="0" xtl="603.37" ytl="144.90" xbr="669.87" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="332" keyframe="1" outside="0" occluded="0" xtl="597.74" ytl="144.90" xbr="664.24" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="333" keyframe="1" outside="0" occluded="0" xtl="592.10" ytl="144.90" xbr="658.60" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="334" keyframe="1" outside="0" occluded="0" xtl="586.46" ytl="144.90" xbr="652.96" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="335" keyframe="1" outside="0" occluded="0" xtl="580.83" ytl="144.90" xbr="647.33" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="336" keyframe="1" outside="0" occluded="0" xtl="575.19" ytl="144.90" xbr="641.69" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="337" keyframe="1" outside="0" occluded="0" xtl="569.55" ytl="144.90" xbr="636.05" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="338" keyframe="1" outside="0" occluded="0" xtl="563.92" ytl="144.90" xbr="630.42" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="339" keyframe="1" outside="0" occluded="0" xtl="558.28" ytl="144.90" xbr="624.78" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="340" keyframe="1" outside="0" occluded="0" xtl="552.65" ytl="144.90" xbr="619.15" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="341" keyframe="1" outside="0" occluded="0" xtl="547.01" ytl="144.90" xbr="613.51" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="342" keyframe="1" outside="0" occluded="0" xtl="541.37" ytl="144.90" xbr="607.87" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="343" keyframe="1" outside="0" occluded="0" xtl="535.74" ytl="144.90" xbr="602.24" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="344" keyframe="1" outside="0" occluded="0" xtl="530.10" ytl="144.90" xbr="596.60" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="345" keyframe="1" outside="0" occluded="0" xtl="524.46" ytl="144.90" xbr="590.96" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="346" keyframe="1" outside="0" occluded="0" xtl="518.83" ytl="144.90" xbr="585.33" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="347" keyframe="1" outside="0" occluded="0" xtl="513.19" ytl="144.90" xbr="579.69" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="348" keyframe="1" outside="0" occluded="0" xtl="507.55" ytl="144.90" xbr="574.05" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="349" keyframe="1" outside="0" occluded="0" xtl="501.92" ytl="144.90" xbr="568.42" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="350" keyframe="1" outside="0" occluded="0" xtl="496.28" ytl="144.90" xbr="562.78" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="351" keyframe="1" outside="0" occluded="0" xtl="490.65" ytl="144.90" xbr="557.15" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="352" keyframe="1" outside="0" occluded="0" xtl="485.01" ytl="144.90" xbr="551.51" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="353" keyframe="1" outside="0" occluded="0" xtl="479.37" ytl="144.90" xbr="545.87" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="354" keyframe="1" outside="0" occluded="0" xtl="473.74" ytl="144.90" xbr="540.24" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="355" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="356" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="357" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="358" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="359" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="360" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="361" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="362" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="363" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="364" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="365" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="366" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="367" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="368" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="369" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="370" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="371" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="372" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="373" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="374" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="375" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="376" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="377" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="378" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="379" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="380" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="381" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="382" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="383" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="384" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="385" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="386" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="387" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="388" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="389" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="390" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="391" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="392" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="393" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="394" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="395" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="396" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="397" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="398" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="399" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="400" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="401" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="402" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="403" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="404" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="405" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="406" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="407" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="408" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="409" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="410" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="411" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="412" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="413" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="414" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="415" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="416" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="417" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="418" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="419" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="420" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="421" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="422" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="423" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="424" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="425" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="426" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="427" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="428" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="429" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="430" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="431" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="432" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="433" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="434" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="435" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="436" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="437" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="438" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="439" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="440" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="441" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="442" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="443" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="444" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="445" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="446" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="447" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="448" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="449" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="450" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="451" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="452" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="453" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="454" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="455" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="456" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="457" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="458" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="459" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="460" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="461" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="462" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="463" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="464" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="465" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="466" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="467" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="468" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="469" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="470" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="471" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="472" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="473" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="474" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="475" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="476" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="477" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="478" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="479" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="480" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="481" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="482" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="483" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="484" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="485" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="486" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="487" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="488" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="489" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="490" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="491" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="492" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="493" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="494" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="495" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="496" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="497" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="498" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
    <box frame="499" keyframe="1" outside="0" occluded="0" xtl="425.40" ytl="144.90" xbr="491.90" ybr="228.90" z_order="0">
      <attribute name="person_id">2</attribute>
    </box>
  </track>
  <track id="4" label="body" source="manual" group_id="3">
    <box frame="78" keyframe="1" outside="0" occluded="0" xtl="636.78" ytl="71.76" xbr="932.46" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="79" keyframe="1" outside="0" occluded="0" xtl="631.82" ytl="71.76" xbr="927.50" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="80" keyframe="1" outside="0" occluded="0" xtl="626.87" ytl="71.76" xbr="922.55" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="81" keyframe="1" outside="0" occluded="0" xtl="621.92" ytl="71.76" xbr="917.60" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="82" keyframe="1" outside="0" occluded="0" xtl="616.97" ytl="71.76" xbr="912.65" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="83" keyframe="1" outside="0" occluded="0" xtl="612.02" ytl="71.76" xbr="907.70" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="84" keyframe="1" outside="0" occluded="0" xtl="607.06" ytl="71.76" xbr="902.74" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="85" keyframe="1" outside="0" occluded="0" xtl="602.11" ytl="71.76" xbr="897.79" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="86" keyframe="1" outside="0" occluded="0" xtl="597.16" ytl="71.76" xbr="892.84" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="87" keyframe="1" outside="0" occluded="0" xtl="592.21" ytl="71.76" xbr="887.89" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="88" keyframe="1" outside="0" occluded="0" xtl="587.25" ytl="71.76" xbr="882.93" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="89" keyframe="1" outside="0" occluded="0" xtl="582.30" ytl="71.76" xbr="877.98" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="90" keyframe="1" outside="0" occluded="0" xtl="577.35" ytl="71.76" xbr="873.03" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="91" keyframe="1" outside="0" occluded="0" xtl="572.40" ytl="71.76" xbr="868.08" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="92" keyframe="1" outside="0" occluded="0" xtl="567.44" ytl="71.76" xbr="863.12" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="93" keyframe="1" outside="0" occluded="0" xtl="562.49" ytl="71.76" xbr="858.17" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="94" keyframe="1" outside="0" occluded="0" xtl="557.54" ytl="71.76" xbr="853.22" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="95" keyframe="1" outside="0" occluded="0" xtl="552.59" ytl="71.76" xbr="848.27" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="96" keyframe="1" outside="0" occluded="0" xtl="547.63" ytl="71.76" xbr="843.31" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="97" keyframe="1" outside="0" occluded="0" xtl="542.68" ytl="71.76" xbr="838.36" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="98" keyframe="1" outside="0" occluded="0" xtl="537.73" ytl="71.76" xbr="833.41" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="99" keyframe="1" outside="0" occluded="0" xtl="532.78" ytl="71.76" xbr="828.46" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="100" keyframe="1" outside="0" occluded="0" xtl="527.82" ytl="71.76" xbr="823.50" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="101" keyframe="1" outside="0" occluded="0" xtl="522.87" ytl="71.76" xbr="818.55" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="102" keyframe="1" outside="0" occluded="0" xtl="517.92" ytl="71.76" xbr="813.60" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="103" keyframe="1" outside="0" occluded="0" xtl="512.97" ytl="71.76" xbr="808.65" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="104" keyframe="1" outside="0" occluded="0" xtl="508.02" ytl="71.76" xbr="803.70" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="105" keyframe="1" outside="0" occluded="0" xtl="503.06" ytl="71.76" xbr="798.74" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="106" keyframe="1" outside="0" occluded="0" xtl="498.11" ytl="71.76" xbr="793.79" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="107" keyframe="1" outside="0" occluded="0" xtl="493.16" ytl="71.76" xbr="788.84" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="108" keyframe="1" outside="0" occluded="0" xtl="488.21" ytl="71.76" xbr="783.89" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="109" keyframe="1" outside="0" occluded="0" xtl="483.25" ytl="71.76" xbr="778.93" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="110" keyframe="1" outside="0" occluded="0" xtl="478.30" ytl="71.76" xbr="773.98" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="111" keyframe="1" outside="0" occluded="0" xtl="473.35" ytl="71.76" xbr="769.03" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="112" keyframe="1" outside="0" occluded="0" xtl="468.40" ytl="71.76" xbr="764.08" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="113" keyframe="1" outside="0" occluded="0" xtl="463.44" ytl="71.76" xbr="759.12" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="114" keyframe="1" outside="0" occluded="0" xtl="458.49" ytl="71.76" xbr="754.17" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="115" keyframe="1" outside="0" occluded="0" xtl="453.54" ytl="71.76" xbr="749.22" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="116" keyframe="1" outside="0" occluded="0" xtl="448.59" ytl="71.76" xbr="744.27" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="117" keyframe="1" outside="0" occluded="0" xtl="443.63" ytl="71.76" xbr="739.31" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="118" keyframe="1" outside="0" occluded="0" xtl="438.68" ytl="71.76" xbr="734.36" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="119" keyframe="1" outside="0" occluded="0" xtl="433.73" ytl="71.76" xbr="729.41" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="120" keyframe="1" outside="0" occluded="0" xtl="428.78" ytl="71.76" xbr="724.46" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="121" keyframe="1" outside="0" occluded="0" xtl="423.82" ytl="71.76" xbr="719.50" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="122" keyframe="1" outside="0" occluded="0" xtl="418.87" ytl="71.76" xbr="714.55" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="123" keyframe="1" outside="0" occluded="0" xtl="413.92" ytl="71.76" xbr="709.60" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="124" keyframe="1" outside="0" occluded="0" xtl="408.97" ytl="71.76" xbr="704.65" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="125" keyframe="1" outside="0" occluded="0" xtl="404.02" ytl="71.76" xbr="699.70" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="126" keyframe="1" outside="0" occluded="0" xtl="399.06" ytl="71.76" xbr="694.74" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="127" keyframe="1" outside="0" occluded="0" xtl="394.11" ytl="71.76" xbr="689.79" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="128" keyframe="1" outside="0" occluded="0" xtl="389.16" ytl="71.76" xbr="684.84" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="129" keyframe="1" outside="0" occluded="0" xtl="384.21" ytl="71.76" xbr="679.89" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="130" keyframe="1" outside="0" occluded="0" xtl="379.25" ytl="71.76" xbr="674.93" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="131" keyframe="1" outside="0" occluded="0" xtl="374.30" ytl="71.76" xbr="669.98" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="132" keyframe="1" outside="0" occluded="0" xtl="369.35" ytl="71.76" xbr="665.03" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="133" keyframe="1" outside="0" occluded="0" xtl="364.40" ytl="71.76" xbr="660.08" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="134" keyframe="1" outside="0" occluded="0" xtl="359.44" ytl="71.76" xbr="655.12" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="135" keyframe="1" outside="0" occluded="0" xtl="354.49" ytl="71.76" xbr="650.17" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="136" keyframe="1" outside="0" occluded="0" xtl="349.54" ytl="71.76" xbr="645.22" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="137" keyframe="1" outside="0" occluded="0" xtl="344.59" ytl="71.76" xbr="640.27" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="138" keyframe="1" outside="0" occluded="0" xtl="339.63" ytl="71.76" xbr="635.31" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="139" keyframe="1" outside="0" occluded="0" xtl="334.68" ytl="71.76" xbr="630.36" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="140" keyframe="1" outside="0" occluded="0" xtl="329.73" ytl="71.76" xbr="625.41" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="141" keyframe="1" outside="0" occluded="0" xtl="324.78" ytl="71.76" xbr="620.46" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="142" keyframe="1" outside="0" occluded="0" xtl="319.82" ytl="71.76" xbr="615.50" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="143" keyframe="1" outside="0" occluded="0" xtl="314.87" ytl="71.76" xbr="610.55" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="144" keyframe="1" outside="0" occluded="0" xtl="309.92" ytl="71.76" xbr="605.60" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="145" keyframe="1" outside="0" occluded="0" xtl="304.97" ytl="71.76" xbr="600.65" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="146" keyframe="1" outside="0" occluded="0" xtl="300.02" ytl="71.76" xbr="595.70" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="147" keyframe="1" outside="0" occluded="0" xtl="295.06" ytl="71.76" xbr="590.74" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="148" keyframe="1" outside="0" occluded="0" xtl="290.11" ytl="71.76" xbr="585.79" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="149" keyframe="1" outside="0" occluded="0" xtl="285.16" ytl="71.76" xbr="580.84" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="150" keyframe="1" outside="0" occluded="0" xtl="280.21" ytl="71.76" xbr="575.89" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="151" keyframe="1" outside="0" occluded="0" xtl="275.25" ytl="71.76" xbr="570.93" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="152" keyframe="1" outside="0" occluded="0" xtl="270.30" ytl="71.76" xbr="565.98" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="153" keyframe="1" outside="0" occluded="0" xtl="265.35" ytl="71.76" xbr="561.03" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="154" keyframe="1" outside="0" occluded="0" xtl="260.40" ytl="71.76" xbr="556.08" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="155" keyframe="1" outside="0" occluded="0" xtl="255.44" ytl="71.76" xbr="551.12" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="156" keyframe="1" outside="0" occluded="0" xtl="250.49" ytl="71.76" xbr="546.17" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="157" keyframe="1" outside="0" occluded="0" xtl="245.54" ytl="71.76" xbr="541.22" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="158" keyframe="1" outside="0" occluded="0" xtl="240.59" ytl="71.76" xbr="536.27" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="159" keyframe="1" outside="0" occluded="0" xtl="235.63" ytl="71.76" xbr="531.31" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="160" keyframe="1" outside="0" occluded="0" xtl="230.68" ytl="71.76" xbr="526.36" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="161" keyframe="1" outside="0" occluded="0" xtl="225.73" ytl="71.76" xbr="521.41" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="162" keyframe="1" outside="0" occluded="0" xtl="220.78" ytl="71.76" xbr="516.46" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="163" keyframe="1" outside="0" occluded="0" xtl="215.82" ytl="71.76" xbr="511.50" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="164" keyframe="1" outside="0" occluded="0" xtl="210.87" ytl="71.76" xbr="506.55" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="165" keyframe="1" outside="0" occluded="0" xtl="205.92" ytl="71.76" xbr="501.60" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="166" keyframe="1" outside="0" occluded="0" xtl="200.97" ytl="71.76" xbr="496.65" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="167" keyframe="1" outside="0" occluded="0" xtl="196.02" ytl="71.76" xbr="491.70" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="168" keyframe="1" outside="0" occluded="0" xtl="191.06" ytl="71.76" xbr="486.74" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="169" keyframe="1" outside="0" occluded="0" xtl="186.11" ytl="71.76" xbr="481.79" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="170" keyframe="1" outside="0" occluded="0" xtl="181.16" ytl="71.76" xbr="476.84" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="171" keyframe="1" outside="0" occluded="0" xtl="176.21" ytl="71.76" xbr="471.89" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="172" keyframe="1" outside="0" occluded="0" xtl="171.25" ytl="71.76" xbr="466.93" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="173" keyframe="1" outside="0" occluded="0" xtl="166.30" ytl="71.76" xbr="461.98" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="174" keyframe="1" outside="0" occluded="0" xtl="161.35" ytl="71.76" xbr="457.03" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="175" keyframe="1" outside="0" occluded="0" xtl="156.40" ytl="71.76" xbr="452.08" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="176" keyframe="1" outside="0" occluded="0" xtl="151.44" ytl="71.76" xbr="447.12" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="177" keyframe="1" outside="0" occluded="0" xtl="146.49" ytl="71.76" xbr="442.17" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="178" keyframe="1" outside="0" occluded="0" xtl="141.54" ytl="71.76" xbr="437.22" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="179" keyframe="1" outside="0" occluded="0" xtl="136.59" ytl="71.76" xbr="432.27" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="180" keyframe="1" outside="0" occluded="0" xtl="131.63" ytl="71.76" xbr="427.31" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="181" keyframe="1" outside="0" occluded="0" xtl="126.68" ytl="71.76" xbr="422.36" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="182" keyframe="1" outside="0" occluded="0" xtl="121.73" ytl="71.76" xbr="417.41" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="183" keyframe="1" outside="0" occluded="0" xtl="116.78" ytl="71.76" xbr="412.46" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="184" keyframe="1" outside="0" occluded="0" xtl="111.82" ytl="71.76" xbr="407.50" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="185" keyframe="1" outside="0" occluded="0" xtl="106.87" ytl="71.76" xbr="402.55" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="186" keyframe="1" outside="0" occluded="0" xtl="101.92" ytl="71.76" xbr="397.60" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="187" keyframe="1" outside="0" occluded="0" xtl="96.97" ytl="71.76" xbr="392.65" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="188" keyframe="1" outside="0" occluded="0" xtl="92.02" ytl="71.76" xbr="387.70" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="189" keyframe="1" outside="0" occluded="0" xtl="87.06" ytl="71.76" xbr="382.74" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="190" keyframe="1" outside="0" occluded="0" xtl="82.11" ytl="71.76" xbr="377.79" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="191" keyframe="1" outside="0" occluded="0" xtl="77.16" ytl="71.76" xbr="372.84" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="192" keyframe="1" outside="0" occluded="0" xtl="72.21" ytl="71.76" xbr="367.89" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="193" keyframe="1" outside="0" occluded="0" xtl="67.25" ytl="71.76" xbr="362.93" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="194" keyframe="1" outside="0" occluded="0" xtl="62.30" ytl="71.76" xbr="357.98" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="195" keyframe="1" outside="0" occluded="0" xtl="57.35" ytl="71.76" xbr="353.03" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="196" keyframe="1" outside="0" occluded="0" xtl="52.40" ytl="71.76" xbr="348.08" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="197" keyframe="1" outside="0" occluded="0" xtl="47.44" ytl="71.76" xbr="343.12" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="198" keyframe="1" outside="0" occluded="0" xtl="42.49" ytl="71.76" xbr="338.17" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="199" keyframe="1" outside="0" occluded="0" xtl="37.54" ytl="71.76" xbr="333.22" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="200" keyframe="1" outside="0" occluded="0" xtl="32.59" ytl="71.76" xbr="328.27" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="201" keyframe="1" outside="0" occluded="0" xtl="27.63" ytl="71.76" xbr="323.31" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="202" keyframe="1" outside="0" occluded="0" xtl="22.68" ytl="71.76" xbr="318.36" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="203" keyframe="1" outside="0" occluded="0" xtl="17.73" ytl="71.76" xbr="313.41" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="204" keyframe="1" outside="0" occluded="0" xtl="12.78" ytl="71.76" xbr="308.46" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="205" keyframe="1" outside="0" occluded="0" xtl="7.82" ytl="71.76" xbr="303.50" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="206" keyframe="1" outside="0" occluded="0" xtl="2.87" ytl="71.76" xbr="298.55" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="207" keyframe="1" outside="0" occluded="0" xtl="-2.08" ytl="71.76" xbr="293.60" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="208" keyframe="1" outside="0" occluded="0" xtl="-7.03" ytl="71.76" xbr="288.65" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="209" keyframe="1" outside="0" occluded="0" xtl="-11.98" ytl="71.76" xbr="283.70" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="210" keyframe="1" outside="0" occluded="0" xtl="-16.94" ytl="71.76" xbr="278.74" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="211" keyframe="1" outside="0" occluded="0" xtl="-21.89" ytl="71.76" xbr="273.79" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="212" keyframe="1" outside="0" occluded="0" xtl="-26.84" ytl="71.76" xbr="268.84" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="213" keyframe="1" outside="0" occluded="0" xtl="-31.79" ytl="71.76" xbr="263.89" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="214" keyframe="1" outside="0" occluded="0" xtl="-36.75" ytl="71.76" xbr="258.93" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="215" keyframe="1" outside="0" occluded="0" xtl="-41.70" ytl="71.76" xbr="253.98" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="216" keyframe="1" outside="0" occluded="0" xtl="-46.65" ytl="71.76" xbr="249.03" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="217" keyframe="1" outside="0" occluded="0" xtl="-51.60" ytl="71.76" xbr="244.08" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="218" keyframe="1" outside="0" occluded="0" xtl="-56.56" ytl="71.76" xbr="239.12" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="219" keyframe="1" outside="0" occluded="0" xtl="-61.51" ytl="71.76" xbr="234.17" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="220" keyframe="1" outside="0" occluded="0" xtl="-66.46" ytl="71.76" xbr="229.22" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="221" keyframe="1" outside="0" occluded="0" xtl="-71.41" ytl="71.76" xbr="224.27" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="222" keyframe="1" outside="0" occluded="0" xtl="-76.37" ytl="71.76" xbr="219.31" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="223" keyframe="1" outside="0" occluded="0" xtl="-81.32" ytl="71.76" xbr="214.36" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="224" keyframe="1" outside="0" occluded="0" xtl="-86.27" ytl="71.76" xbr="209.41" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="225" keyframe="1" outside="0" occluded="0" xtl="-91.22" ytl="71.76" xbr="204.46" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="226" keyframe="1" outside="0" occluded="0" xtl="-96.18" ytl="71.76" xbr="199.50" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="227" keyframe="1" outside="0" occluded="0" xtl="-101.13" ytl="71.76" xbr="194.55" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="228" keyframe="1" outside="0" occluded="0" xtl="-106.08" ytl="71.76" xbr="189.60" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="229" keyframe="1" outside="0" occluded="0" xtl="-111.03" ytl="71.76" xbr="184.65" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="230" keyframe="1" outside="0" occluded="0" xtl="-115.98" ytl="71.76" xbr="179.70" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="231" keyframe="1" outside="0" occluded="0" xtl="-120.94" ytl="71.76" xbr="174.74" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="232" keyframe="1" outside="0" occluded="0" xtl="-125.89" ytl="71.76" xbr="169.79" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="233" keyframe="1" outside="0" occluded="0" xtl="-130.84" ytl="71.76" xbr="164.84" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="234" keyframe="1" outside="0" occluded="0" xtl="-135.79" ytl="71.76" xbr="159.89" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="235" keyframe="1" outside="0" occluded="0" xtl="-140.75" ytl="71.76" xbr="154.93" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="236" keyframe="1" outside="0" occluded="0" xtl="-145.70" ytl="71.76" xbr="149.98" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="237" keyframe="1" outside="0" occluded="0" xtl="-150.65" ytl="71.76" xbr="145.03" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="238" keyframe="1" outside="0" occluded="0" xtl="-155.60" ytl="71.76" xbr="140.08" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="239" keyframe="1" outside="0" occluded="0" xtl="-160.56" ytl="71.76" xbr="135.12" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="240" keyframe="1" outside="0" occluded="0" xtl="-165.51" ytl="71.76" xbr="130.17" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="241" keyframe="1" outside="0" occluded="0" xtl="-170.46" ytl="71.76" xbr="125.22" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="242" keyframe="1" outside="0" occluded="0" xtl="-175.41" ytl="71.76" xbr="120.27" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="243" keyframe="1" outside="0" occluded="0" xtl="-180.37" ytl="71.76" xbr="115.31" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="244" keyframe="1" outside="0" occluded="0" xtl="-185.32" ytl="71.76" xbr="110.36" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="245" keyframe="1" outside="0" occluded="0" xtl="-190.27" ytl="71.76" xbr="105.41" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="246" keyframe="1" outside="0" occluded="0" xtl="-195.22" ytl="71.76" xbr="100.46" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="247" keyframe="1" outside="0" occluded="0" xtl="-200.18" ytl="71.76" xbr="95.50" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="248" keyframe="1" outside="0" occluded="0" xtl="-205.13" ytl="71.76" xbr="90.55" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="249" keyframe="1" outside="0" occluded="0" xtl="-210.08" ytl="71.76" xbr="85.60" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="250" keyframe="1" outside="0" occluded="0" xtl="-215.03" ytl="71.76" xbr="80.65" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="251" keyframe="1" outside="0" occluded="0" xtl="-219.98" ytl="71.76" xbr="75.70" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="252" keyframe="1" outside="0" occluded="0" xtl="-224.94" ytl="71.76" xbr="70.74" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="253" keyframe="1" outside="0" occluded="0" xtl="-229.89" ytl="71.76" xbr="65.79" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="254" keyframe="1" outside="0" occluded="0" xtl="-234.84" ytl="71.76" xbr="60.84" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="255" keyframe="1" outside="0" occluded="0" xtl="-239.79" ytl="71.76" xbr="55.89" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="256" keyframe="1" outside="0" occluded="0" xtl="-244.75" ytl="71.76" xbr="50.93" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="257" keyframe="1" outside="0" occluded="0" xtl="-249.70" ytl="71.76" xbr="45.98" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="258" keyframe="1" outside="0" occluded="0" xtl="-254.65" ytl="71.76" xbr="41.03" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="259" keyframe="1" outside="0" occluded="0" xtl="-259.60" ytl="71.76" xbr="36.08" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="260" keyframe="1" outside="0" occluded="0" xtl="-264.56" ytl="71.76" xbr="31.12" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="261" keyframe="1" outside="0" occluded="0" xtl="-269.51" ytl="71.76" xbr="26.17" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="262" keyframe="1" outside="0" occluded="0" xtl="-274.46" ytl="71.76" xbr="21.22" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="263" keyframe="1" outside="0" occluded="0" xtl="-279.41" ytl="71.76" xbr="16.27" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="264" keyframe="1" outside="0" occluded="0" xtl="-284.37" ytl="71.76" xbr="11.31" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="265" keyframe="1" outside="0" occluded="0" xtl="-289.32" ytl="71.76" xbr="6.36" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="266" keyframe="1" outside="0" occluded="0" xtl="-294.27" ytl="71.76" xbr="1.41" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="267" keyframe="1" outside="1" occluded="0" xtl="-294.27" ytl="71.76" xbr="1.41" ybr="490.08" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
  </track>
  <track id="5" label="face" source="manual" group_id="3">
    <box frame="94" keyframe="1" outside="0" occluded="0" xtl="637.34" ytl="107.88" xbr="717.14" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="95" keyframe="1" outside="0" occluded="0" xtl="632.39" ytl="107.88" xbr="712.19" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="96" keyframe="1" outside="0" occluded="0" xtl="627.43" ytl="107.88" xbr="707.23" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="97" keyframe="1" outside="0" occluded="0" xtl="622.48" ytl="107.88" xbr="702.28" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="98" keyframe="1" outside="0" occluded="0" xtl="617.53" ytl="107.88" xbr="697.33" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="99" keyframe="1" outside="0" occluded="0" xtl="612.58" ytl="107.88" xbr="692.38" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="100" keyframe="1" outside="0" occluded="0" xtl="607.62" ytl="107.88" xbr="687.42" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="101" keyframe="1" outside="0" occluded="0" xtl="602.67" ytl="107.88" xbr="682.47" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="102" keyframe="1" outside="0" occluded="0" xtl="597.72" ytl="107.88" xbr="677.52" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="103" keyframe="1" outside="0" occluded="0" xtl="592.77" ytl="107.88" xbr="672.57" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="104" keyframe="1" outside="0" occluded="0" xtl="587.82" ytl="107.88" xbr="667.62" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="105" keyframe="1" outside="0" occluded="0" xtl="582.86" ytl="107.88" xbr="662.66" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="106" keyframe="1" outside="0" occluded="0" xtl="577.91" ytl="107.88" xbr="657.71" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="107" keyframe="1" outside="0" occluded="0" xtl="572.96" ytl="107.88" xbr="652.76" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="108" keyframe="1" outside="0" occluded="0" xtl="568.01" ytl="107.88" xbr="647.81" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="109" keyframe="1" outside="0" occluded="0" xtl="563.05" ytl="107.88" xbr="642.85" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="110" keyframe="1" outside="0" occluded="0" xtl="558.10" ytl="107.88" xbr="637.90" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="111" keyframe="1" outside="0" occluded="0" xtl="553.15" ytl="107.88" xbr="632.95" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="112" keyframe="1" outside="0" occluded="0" xtl="548.20" ytl="107.88" xbr="628.00" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="113" keyframe="1" outside="0" occluded="0" xtl="543.24" ytl="107.88" xbr="623.04" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="114" keyframe="1" outside="0" occluded="0" xtl="538.29" ytl="107.88" xbr="618.09" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="115" keyframe="1" outside="0" occluded="0" xtl="533.34" ytl="107.88" xbr="613.14" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="116" keyframe="1" outside="0" occluded="0" xtl="528.39" ytl="107.88" xbr="608.19" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="117" keyframe="1" outside="0" occluded="0" xtl="523.43" ytl="107.88" xbr="603.23" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="118" keyframe="1" outside="0" occluded="0" xtl="518.48" ytl="107.88" xbr="598.28" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="119" keyframe="1" outside="0" occluded="0" xtl="513.53" ytl="107.88" xbr="593.33" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="120" keyframe="1" outside="0" occluded="0" xtl="508.58" ytl="107.88" xbr="588.38" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="121" keyframe="1" outside="0" occluded="0" xtl="503.62" ytl="107.88" xbr="583.42" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="122" keyframe="1" outside="0" occluded="0" xtl="498.67" ytl="107.88" xbr="578.47" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="123" keyframe="1" outside="0" occluded="0" xtl="493.72" ytl="107.88" xbr="573.52" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="124" keyframe="1" outside="0" occluded="0" xtl="488.77" ytl="107.88" xbr="568.57" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="125" keyframe="1" outside="0" occluded="0" xtl="483.82" ytl="107.88" xbr="563.62" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="126" keyframe="1" outside="0" occluded="0" xtl="478.86" ytl="107.88" xbr="558.66" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="127" keyframe="1" outside="0" occluded="0" xtl="473.91" ytl="107.88" xbr="553.71" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="128" keyframe="1" outside="0" occluded="0" xtl="468.96" ytl="107.88" xbr="548.76" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="129" keyframe="1" outside="0" occluded="0" xtl="464.01" ytl="107.88" xbr="543.81" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="130" keyframe="1" outside="0" occluded="0" xtl="459.05" ytl="107.88" xbr="538.85" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="131" keyframe="1" outside="0" occluded="0" xtl="454.10" ytl="107.88" xbr="533.90" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="132" keyframe="1" outside="0" occluded="0" xtl="449.15" ytl="107.88" xbr="528.95" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="133" keyframe="1" outside="0" occluded="0" xtl="444.20" ytl="107.88" xbr="524.00" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="134" keyframe="1" outside="0" occluded="0" xtl="439.24" ytl="107.88" xbr="519.04" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="135" keyframe="1" outside="0" occluded="0" xtl="434.29" ytl="107.88" xbr="514.09" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="136" keyframe="1" outside="0" occluded="0" xtl="429.34" ytl="107.88" xbr="509.14" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="137" keyframe="1" outside="0" occluded="0" xtl="424.39" ytl="107.88" xbr="504.19" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="138" keyframe="1" outside="0" occluded="0" xtl="419.43" ytl="107.88" xbr="499.23" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="139" keyframe="1" outside="0" occluded="0" xtl="414.48" ytl="107.88" xbr="494.28" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="140" keyframe="1" outside="0" occluded="0" xtl="409.53" ytl="107.88" xbr="489.33" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="141" keyframe="1" outside="0" occluded="0" xtl="404.58" ytl="107.88" xbr="484.38" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="142" keyframe="1" outside="0" occluded="0" xtl="399.62" ytl="107.88" xbr="479.42" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="143" keyframe="1" outside="0" occluded="0" xtl="394.67" ytl="107.88" xbr="474.47" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="144" keyframe="1" outside="0" occluded="0" xtl="389.72" ytl="107.88" xbr="469.52" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="145" keyframe="1" outside="0" occluded="0" xtl="384.77" ytl="107.88" xbr="464.57" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="146" keyframe="1" outside="0" occluded="0" xtl="379.82" ytl="107.88" xbr="459.62" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="147" keyframe="1" outside="0" occluded="0" xtl="374.86" ytl="107.88" xbr="454.66" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="148" keyframe="1" outside="0" occluded="0" xtl="369.91" ytl="107.88" xbr="449.71" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="149" keyframe="1" outside="0" occluded="0" xtl="364.96" ytl="107.88" xbr="444.76" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="150" keyframe="1" outside="0" occluded="0" xtl="360.01" ytl="107.88" xbr="439.81" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="151" keyframe="1" outside="0" occluded="0" xtl="355.05" ytl="107.88" xbr="434.85" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="152" keyframe="1" outside="0" occluded="0" xtl="350.10" ytl="107.88" xbr="429.90" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="153" keyframe="1" outside="0" occluded="0" xtl="345.15" ytl="107.88" xbr="424.95" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="154" keyframe="1" outside="0" occluded="0" xtl="340.20" ytl="107.88" xbr="420.00" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="155" keyframe="1" outside="0" occluded="0" xtl="335.24" ytl="107.88" xbr="415.04" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="156" keyframe="1" outside="0" occluded="0" xtl="330.29" ytl="107.88" xbr="410.09" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="157" keyframe="1" outside="0" occluded="0" xtl="325.34" ytl="107.88" xbr="405.14" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="158" keyframe="1" outside="0" occluded="0" xtl="320.39" ytl="107.88" xbr="400.19" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="159" keyframe="1" outside="0" occluded="0" xtl="315.43" ytl="107.88" xbr="395.23" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="160" keyframe="1" outside="0" occluded="0" xtl="310.48" ytl="107.88" xbr="390.28" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="161" keyframe="1" outside="0" occluded="0" xtl="305.53" ytl="107.88" xbr="385.33" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="162" keyframe="1" outside="0" occluded="0" xtl="300.58" ytl="107.88" xbr="380.38" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="163" keyframe="1" outside="0" occluded="0" xtl="295.62" ytl="107.88" xbr="375.42" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="164" keyframe="1" outside="0" occluded="0" xtl="290.67" ytl="107.88" xbr="370.47" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="165" keyframe="1" outside="0" occluded="0" xtl="285.72" ytl="107.88" xbr="365.52" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="166" keyframe="1" outside="0" occluded="0" xtl="280.77" ytl="107.88" xbr="360.57" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="167" keyframe="1" outside="0" occluded="0" xtl="275.82" ytl="107.88" xbr="355.62" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="168" keyframe="1" outside="0" occluded="0" xtl="270.86" ytl="107.88" xbr="350.66" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="169" keyframe="1" outside="0" occluded="0" xtl="265.91" ytl="107.88" xbr="345.71" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="170" keyframe="1" outside="0" occluded="0" xtl="260.96" ytl="107.88" xbr="340.76" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="171" keyframe="1" outside="0" occluded="0" xtl="256.01" ytl="107.88" xbr="335.81" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="172" keyframe="1" outside="0" occluded="0" xtl="251.05" ytl="107.88" xbr="330.85" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="173" keyframe="1" outside="0" occluded="0" xtl="246.10" ytl="107.88" xbr="325.90" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="174" keyframe="1" outside="0" occluded="0" xtl="241.15" ytl="107.88" xbr="320.95" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="175" keyframe="1" outside="0" occluded="0" xtl="236.20" ytl="107.88" xbr="316.00" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="176" keyframe="1" outside="0" occluded="0" xtl="231.24" ytl="107.88" xbr="311.04" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="177" keyframe="1" outside="0" occluded="0" xtl="226.29" ytl="107.88" xbr="306.09" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="178" keyframe="1" outside="0" occluded="0" xtl="221.34" ytl="107.88" xbr="301.14" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="179" keyframe="1" outside="0" occluded="0" xtl="216.39" ytl="107.88" xbr="296.19" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="180" keyframe="1" outside="0" occluded="0" xtl="211.43" ytl="107.88" xbr="291.23" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="181" keyframe="1" outside="0" occluded="0" xtl="206.48" ytl="107.88" xbr="286.28" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="182" keyframe="1" outside="0" occluded="0" xtl="201.53" ytl="107.88" xbr="281.33" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="183" keyframe="1" outside="0" occluded="0" xtl="196.58" ytl="107.88" xbr="276.38" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="184" keyframe="1" outside="0" occluded="0" xtl="191.62" ytl="107.88" xbr="271.42" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="185" keyframe="1" outside="0" occluded="0" xtl="186.67" ytl="107.88" xbr="266.47" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="186" keyframe="1" outside="0" occluded="0" xtl="181.72" ytl="107.88" xbr="261.52" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="187" keyframe="1" outside="0" occluded="0" xtl="176.77" ytl="107.88" xbr="256.57" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="188" keyframe="1" outside="0" occluded="0" xtl="171.82" ytl="107.88" xbr="251.62" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="189" keyframe="1" outside="0" occluded="0" xtl="166.86" ytl="107.88" xbr="246.66" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="190" keyframe="1" outside="0" occluded="0" xtl="161.91" ytl="107.88" xbr="241.71" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="191" keyframe="1" outside="0" occluded="0" xtl="156.96" ytl="107.88" xbr="236.76" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="192" keyframe="1" outside="0" occluded="0" xtl="152.01" ytl="107.88" xbr="231.81" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="193" keyframe="1" outside="0" occluded="0" xtl="147.05" ytl="107.88" xbr="226.85" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="194" keyframe="1" outside="0" occluded="0" xtl="142.10" ytl="107.88" xbr="221.90" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="195" keyframe="1" outside="0" occluded="0" xtl="137.15" ytl="107.88" xbr="216.95" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="196" keyframe="1" outside="0" occluded="0" xtl="132.20" ytl="107.88" xbr="212.00" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="197" keyframe="1" outside="0" occluded="0" xtl="127.24" ytl="107.88" xbr="207.04" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="198" keyframe="1" outside="0" occluded="0" xtl="122.29" ytl="107.88" xbr="202.09" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="199" keyframe="1" outside="0" occluded="0" xtl="117.34" ytl="107.88" xbr="197.14" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="200" keyframe="1" outside="0" occluded="0" xtl="112.39" ytl="107.88" xbr="192.19" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="201" keyframe="1" outside="0" occluded="0" xtl="107.43" ytl="107.88" xbr="187.23" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="202" keyframe="1" outside="0" occluded="0" xtl="102.48" ytl="107.88" xbr="182.28" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="203" keyframe="1" outside="0" occluded="0" xtl="97.53" ytl="107.88" xbr="177.33" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="204" keyframe="1" outside="0" occluded="0" xtl="92.58" ytl="107.88" xbr="172.38" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="205" keyframe="1" outside="0" occluded="0" xtl="87.62" ytl="107.88" xbr="167.42" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="206" keyframe="1" outside="0" occluded="0" xtl="82.67" ytl="107.88" xbr="162.47" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="207" keyframe="1" outside="0" occluded="0" xtl="77.72" ytl="107.88" xbr="157.52" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="208" keyframe="1" outside="0" occluded="0" xtl="72.77" ytl="107.88" xbr="152.57" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="209" keyframe="1" outside="0" occluded="0" xtl="67.82" ytl="107.88" xbr="147.62" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="210" keyframe="1" outside="0" occluded="0" xtl="62.86" ytl="107.88" xbr="142.66" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="211" keyframe="1" outside="0" occluded="0" xtl="57.91" ytl="107.88" xbr="137.71" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="212" keyframe="1" outside="0" occluded="0" xtl="52.96" ytl="107.88" xbr="132.76" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="213" keyframe="1" outside="0" occluded="0" xtl="48.01" ytl="107.88" xbr="127.81" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="214" keyframe="1" outside="0" occluded="0" xtl="43.05" ytl="107.88" xbr="122.85" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="215" keyframe="1" outside="0" occluded="0" xtl="38.10" ytl="107.88" xbr="117.90" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="216" keyframe="1" outside="0" occluded="0" xtl="33.15" ytl="107.88" xbr="112.95" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="217" keyframe="1" outside="0" occluded="0" xtl="28.20" ytl="107.88" xbr="108.00" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="218" keyframe="1" outside="0" occluded="0" xtl="23.24" ytl="107.88" xbr="103.04" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="219" keyframe="1" outside="0" occluded="0" xtl="18.29" ytl="107.88" xbr="98.09" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="220" keyframe="1" outside="0" occluded="0" xtl="13.34" ytl="107.88" xbr="93.14" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="221" keyframe="1" outside="0" occluded="0" xtl="8.39" ytl="107.88" xbr="88.19" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="222" keyframe="1" outside="0" occluded="0" xtl="3.43" ytl="107.88" xbr="83.23" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="223" keyframe="1" outside="0" occluded="0" xtl="-1.52" ytl="107.88" xbr="78.28" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="224" keyframe="1" outside="0" occluded="0" xtl="-6.47" ytl="107.88" xbr="73.33" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="225" keyframe="1" outside="0" occluded="0" xtl="-11.42" ytl="107.88" xbr="68.38" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="226" keyframe="1" outside="0" occluded="0" xtl="-16.38" ytl="107.88" xbr="63.42" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="227" keyframe="1" outside="0" occluded="0" xtl="-21.33" ytl="107.88" xbr="58.47" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="228" keyframe="1" outside="0" occluded="0" xtl="-26.28" ytl="107.88" xbr="53.52" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="229" keyframe="1" outside="0" occluded="0" xtl="-31.23" ytl="107.88" xbr="48.57" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="230" keyframe="1" outside="0" occluded="0" xtl="-36.18" ytl="107.88" xbr="43.62" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="231" keyframe="1" outside="0" occluded="0" xtl="-41.14" ytl="107.88" xbr="38.66" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="232" keyframe="1" outside="0" occluded="0" xtl="-46.09" ytl="107.88" xbr="33.71" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="233" keyframe="1" outside="0" occluded="0" xtl="-51.04" ytl="107.88" xbr="28.76" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="234" keyframe="1" outside="0" occluded="0" xtl="-55.99" ytl="107.88" xbr="23.81" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="235" keyframe="1" outside="0" occluded="0" xtl="-60.95" ytl="107.88" xbr="18.85" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="236" keyframe="1" outside="0" occluded="0" xtl="-65.90" ytl="107.88" xbr="13.90" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="237" keyframe="1" outside="0" occluded="0" xtl="-70.85" ytl="107.88" xbr="8.95" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="238" keyframe="1" outside="0" occluded="0" xtl="-75.80" ytl="107.88" xbr="4.00" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
    <box frame="239" keyframe="1" outside="1" occluded="0" xtl="-75.80" ytl="107.88" xbr="4.00" ybr="208.68" z_order="0">
      <attribute name="person_id">3</attribute>
    </box>
  </track>
  <track id="6" label="body" source="manual" group_id="4">
    <box frame="99" keyframe="1" outside="0" occluded="0" xtl="-175.01" ytl="157.00" xbr="0.99" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="100" keyframe="1" outside="0" occluded="0" xtl="-168.81" ytl="157.00" xbr="7.19" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="101" keyframe="1" outside="0" occluded="0" xtl="-163.46" ytl="157.00" xbr="12.54" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="102" keyframe="1" outside="0" occluded="0" xtl="-159.00" ytl="157.00" xbr="17.00" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="103" keyframe="1" outside="0" occluded="0" xtl="-155.40" ytl="157.00" xbr="20.60" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="104" keyframe="1" outside="0" occluded="0" xtl="-152.65" ytl="157.00" xbr="23.35" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="105" keyframe="1" outside="0" occluded="0" xtl="-150.72" ytl="157.00" xbr="25.28" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="106" keyframe="1" outside="0" occluded="0" xtl="-149.54" ytl="157.00" xbr="26.46" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="107" keyframe="1" outside="0" occluded="0" xtl="-149.05" ytl="157.00" xbr="26.95" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="108" keyframe="1" outside="0" occluded="0" xtl="-149.17" ytl="157.00" xbr="26.83" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="109" keyframe="1" outside="0" occluded="0" xtl="-149.81" ytl="157.00" xbr="26.19" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="110" keyframe="1" outside="0" occluded="0" xtl="-150.86" ytl="157.00" xbr="25.14" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="111" keyframe="1" outside="0" occluded="0" xtl="-152.21" ytl="157.00" xbr="23.79" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="112" keyframe="1" outside="0" occluded="0" xtl="-153.74" ytl="157.00" xbr="22.26" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="113" keyframe="1" outside="0" occluded="0" xtl="-155.33" ytl="157.00" xbr="20.67" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="114" keyframe="1" outside="0" occluded="0" xtl="-156.86" ytl="157.00" xbr="19.14" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="115" keyframe="1" outside="0" occluded="0" xtl="-158.20" ytl="157.00" xbr="17.80" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="116" keyframe="1" outside="0" occluded="0" xtl="-159.25" ytl="157.00" xbr="16.75" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="117" keyframe="1" outside="0" occluded="0" xtl="-159.89" ytl="157.00" xbr="16.11" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="118" keyframe="1" outside="0" occluded="0" xtl="-160.01" ytl="157.00" xbr="15.99" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="119" keyframe="1" outside="0" occluded="0" xtl="-159.52" ytl="157.00" xbr="16.48" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="120" keyframe="1" outside="0" occluded="0" xtl="-158.35" ytl="157.00" xbr="17.65" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="121" keyframe="1" outside="0" occluded="0" xtl="-156.41" ytl="157.00" xbr="19.59" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="122" keyframe="1" outside="0" occluded="0" xtl="-153.66" ytl="157.00" xbr="22.34" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="123" keyframe="1" outside="0" occluded="0" xtl="-150.07" ytl="157.00" xbr="25.93" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="124" keyframe="1" outside="0" occluded="0" xtl="-145.60" ytl="157.00" xbr="30.40" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="125" keyframe="1" outside="0" occluded="0" xtl="-140.25" ytl="157.00" xbr="35.75" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="126" keyframe="1" outside="0" occluded="0" xtl="-134.05" ytl="157.00" xbr="41.95" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="127" keyframe="1" outside="0" occluded="0" xtl="-127.01" ytl="157.00" xbr="48.99" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="128" keyframe="1" outside="0" occluded="0" xtl="-119.18" ytl="157.00" xbr="56.82" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="129" keyframe="1" outside="0" occluded="0" xtl="-110.63" ytl="157.00" xbr="65.37" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="130" keyframe="1" outside="0" occluded="0" xtl="-101.43" ytl="157.00" xbr="74.57" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="131" keyframe="1" outside="0" occluded="0" xtl="-91.66" ytl="157.00" xbr="84.34" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="132" keyframe="1" outside="0" occluded="0" xtl="-81.43" ytl="157.00" xbr="94.57" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="133" keyframe="1" outside="0" occluded="0" xtl="-70.84" ytl="157.00" xbr="105.16" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="134" keyframe="1" outside="0" occluded="0" xtl="-60.01" ytl="157.00" xbr="115.99" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="135" keyframe="1" outside="0" occluded="0" xtl="-49.06" ytl="157.00" xbr="126.94" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="136" keyframe="1" outside="0" occluded="0" xtl="-38.11" ytl="157.00" xbr="137.89" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="137" keyframe="1" outside="0" occluded="0" xtl="-27.28" ytl="157.00" xbr="148.72" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="138" keyframe="1" outside="0" occluded="1" xtl="-16.70" ytl="157.00" xbr="159.30" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="139" keyframe="1" outside="0" occluded="1" xtl="-6.47" ytl="157.00" xbr="169.53" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="140" keyframe="1" outside="0" occluded="1" xtl="3.30" ytl="157.00" xbr="179.30" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="141" keyframe="1" outside="0" occluded="1" xtl="12.50" ytl="157.00" xbr="188.50" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="142" keyframe="1" outside="0" occluded="1" xtl="21.06" ytl="157.00" xbr="197.06" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="143" keyframe="1" outside="0" occluded="1" xtl="28.88" ytl="157.00" xbr="204.88" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="144" keyframe="1" outside="0" occluded="1" xtl="35.92" ytl="157.00" xbr="211.92" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="145" keyframe="1" outside="0" occluded="1" xtl="42.13" ytl="157.00" xbr="218.13" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="146" keyframe="1" outside="0" occluded="1" xtl="47.47" ytl="157.00" xbr="223.47" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="147" keyframe="1" outside="0" occluded="1" xtl="51.94" ytl="157.00" xbr="227.94" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="148" keyframe="1" outside="0" occluded="1" xtl="55.54" ytl="157.00" xbr="231.54" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="149" keyframe="1" outside="0" occluded="1" xtl="58.29" ytl="157.00" xbr="234.29" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="150" keyframe="1" outside="0" occluded="1" xtl="60.22" ytl="157.00" xbr="236.22" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="151" keyframe="1" outside="0" occluded="1" xtl="61.40" ytl="157.00" xbr="237.40" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="152" keyframe="1" outside="0" occluded="1" xtl="61.88" ytl="157.00" xbr="237.88" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="153" keyframe="1" outside="0" occluded="1" xtl="61.76" ytl="157.00" xbr="237.76" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="154" keyframe="1" outside="0" occluded="1" xtl="61.13" ytl="157.00" xbr="237.13" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="155" keyframe="1" outside="0" occluded="1" xtl="60.08" ytl="157.00" xbr="236.08" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="156" keyframe="1" outside="0" occluded="1" xtl="58.73" ytl="157.00" xbr="234.73" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="157" keyframe="1" outside="0" occluded="1" xtl="57.20" ytl="157.00" xbr="233.20" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="158" keyframe="1" outside="0" occluded="1" xtl="55.61" ytl="157.00" xbr="231.61" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="159" keyframe="1" outside="0" occluded="1" xtl="54.08" ytl="157.00" xbr="230.08" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="160" keyframe="1" outside="0" occluded="1" xtl="52.73" ytl="157.00" xbr="228.73" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="161" keyframe="1" outside="0" occluded="1" xtl="51.69" ytl="157.00" xbr="227.69" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="162" keyframe="1" outside="0" occluded="1" xtl="51.05" ytl="157.00" xbr="227.05" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="163" keyframe="1" outside="0" occluded="1" xtl="50.93" ytl="157.00" xbr="226.93" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="164" keyframe="1" outside="0" occluded="1" xtl="51.41" ytl="157.00" xbr="227.41" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="165" keyframe="1" outside="0" occluded="1" xtl="52.59" ytl="157.00" xbr="228.59" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="166" keyframe="1" outside="0" occluded="1" xtl="54.53" ytl="157.00" xbr="230.53" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="167" keyframe="1" outside="0" occluded="1" xtl="57.27" ytl="157.00" xbr="233.27" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="168" keyframe="1" outside="0" occluded="1" xtl="60.87" ytl="157.00" xbr="236.87" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="169" keyframe="1" outside="0" occluded="1" xtl="65.34" ytl="157.00" xbr="241.34" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="170" keyframe="1" outside="0" occluded="1" xtl="134.68" ytl="157.00" xbr="310.68" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="171" keyframe="1" outside="0" occluded="1" xtl="132.04" ytl="157.00" xbr="308.04" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="172" keyframe="1" outside="0" occluded="1" xtl="130.22" ytl="157.00" xbr="306.22" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="173" keyframe="1" outside="0" occluded="1" xtl="129.19" ytl="157.00" xbr="305.19" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="174" keyframe="1" outside="0" occluded="1" xtl="128.89" ytl="157.00" xbr="304.89" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="175" keyframe="1" outside="0" occluded="1" xtl="129.24" ytl="157.00" xbr="305.24" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="176" keyframe="1" outside="0" occluded="1" xtl="130.15" ytl="157.00" xbr="306.15" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="177" keyframe="1" outside="0" occluded="1" xtl="131.53" ytl="157.00" xbr="307.53" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="178" keyframe="1" outside="0" occluded="1" xtl="133.26" ytl="157.00" xbr="309.26" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="179" keyframe="1" outside="0" occluded="1" xtl="135.24" ytl="157.00" xbr="311.24" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="180" keyframe="1" outside="0" occluded="1" xtl="137.33" ytl="157.00" xbr="313.33" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="181" keyframe="1" outside="0" occluded="1" xtl="139.43" ytl="157.00" xbr="315.43" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="182" keyframe="1" outside="0" occluded="1" xtl="141.40" ytl="157.00" xbr="317.40" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="183" keyframe="1" outside="0" occluded="1" xtl="143.14" ytl="157.00" xbr="319.14" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="184" keyframe="1" outside="0" occluded="1" xtl="144.51" ytl="157.00" xbr="320.51" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="185" keyframe="1" outside="0" occluded="1" xtl="145.43" ytl="157.00" xbr="321.43" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="186" keyframe="1" outside="0" occluded="1" xtl="145.77" ytl="157.00" xbr="321.77" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="187" keyframe="1" outside="0" occluded="1" xtl="145.47" ytl="157.00" xbr="321.47" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="188" keyframe="1" outside="0" occluded="1" xtl="144.45" ytl="157.00" xbr="320.45" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="189" keyframe="1" outside="0" occluded="1" xtl="142.63" ytl="157.00" xbr="318.63" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="190" keyframe="1" outside="0" occluded="1" xtl="139.98" ytl="157.00" xbr="315.98" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="191" keyframe="1" outside="0" occluded="1" xtl="136.47" ytl="157.00" xbr="312.47" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="192" keyframe="1" outside="0" occluded="1" xtl="132.09" ytl="157.00" xbr="308.09" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="193" keyframe="1" outside="0" occluded="1" xtl="126.83" ytl="157.00" xbr="302.83" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="194" keyframe="1" outside="0" occluded="1" xtl="120.72" ytl="157.00" xbr="296.72" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="195" keyframe="1" outside="0" occluded="1" xtl="113.80" ytl="157.00" xbr="289.80" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="196" keyframe="1" outside="0" occluded="1" xtl="106.13" ytl="157.00" xbr="282.13" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="197" keyframe="1" outside="0" occluded="1" xtl="97.76" ytl="157.00" xbr="273.76" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="198" keyframe="1" outside="0" occluded="1" xtl="88.78" ytl="157.00" xbr="264.78" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="199" keyframe="1" outside="0" occluded="1" xtl="79.29" ytl="157.00" xbr="255.29" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="200" keyframe="1" outside="0" occluded="1" xtl="69.39" ytl="157.00" xbr="245.39" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="201" keyframe="1" outside="0" occluded="1" xtl="59.19" ytl="157.00" xbr="235.19" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="202" keyframe="1" outside="0" occluded="1" xtl="48.81" ytl="157.00" xbr="224.81" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="203" keyframe="1" outside="0" occluded="1" xtl="38.36" ytl="157.00" xbr="214.36" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="204" keyframe="1" outside="0" occluded="1" xtl="27.98" ytl="157.00" xbr="203.98" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="205" keyframe="1" outside="0" occluded="1" xtl="17.78" ytl="157.00" xbr="193.78" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="206" keyframe="1" outside="0" occluded="1" xtl="7.87" ytl="157.00" xbr="183.87" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="207" keyframe="1" outside="0" occluded="1" xtl="-1.62" ytl="157.00" xbr="174.38" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="208" keyframe="1" outside="0" occluded="1" xtl="-10.59" ytl="157.00" xbr="165.41" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="209" keyframe="1" outside="0" occluded="1" xtl="-18.96" ytl="157.00" xbr="157.04" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="210" keyframe="1" outside="0" occluded="1" xtl="-26.64" ytl="157.00" xbr="149.36" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="211" keyframe="1" outside="0" occluded="1" xtl="-33.56" ytl="157.00" xbr="142.44" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="212" keyframe="1" outside="0" occluded="1" xtl="-39.66" ytl="157.00" xbr="136.34" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="213" keyframe="1" outside="0" occluded="1" xtl="-44.92" ytl="157.00" xbr="131.08" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="214" keyframe="1" outside="0" occluded="1" xtl="-49.31" ytl="157.00" xbr="126.69" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="215" keyframe="1" outside="0" occluded="1" xtl="-52.82" ytl="157.00" xbr="123.18" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="216" keyframe="1" outside="0" occluded="1" xtl="-55.46" ytl="157.00" xbr="120.54" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="217" keyframe="1" outside="0" occluded="1" xtl="-57.28" ytl="157.00" xbr="118.72" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="218" keyframe="1" outside="0" occluded="1" xtl="-58.31" ytl="157.00" xbr="117.69" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="219" keyframe="1" outside="0" occluded="1" xtl="-58.61" ytl="157.00" xbr="117.39" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="220" keyframe="1" outside="0" occluded="1" xtl="-58.26" ytl="157.00" xbr="117.74" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="221" keyframe="1" outside="0" occluded="1" xtl="-57.35" ytl="157.00" xbr="118.65" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="222" keyframe="1" outside="0" occluded="1" xtl="-55.97" ytl="157.00" xbr="120.03" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="223" keyframe="1" outside="0" occluded="1" xtl="-54.24" ytl="157.00" xbr="121.76" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="224" keyframe="1" outside="0" occluded="1" xtl="-52.26" ytl="157.00" xbr="123.74" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="225" keyframe="1" outside="0" occluded="1" xtl="-50.17" ytl="157.00" xbr="125.83" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="226" keyframe="1" outside="0" occluded="1" xtl="-48.07" ytl="157.00" xbr="127.93" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="227" keyframe="1" outside="0" occluded="1" xtl="-46.10" ytl="157.00" xbr="129.90" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="228" keyframe="1" outside="0" occluded="1" xtl="-44.36" ytl="157.00" xbr="131.64" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="229" keyframe="1" outside="0" occluded="1" xtl="-42.99" ytl="157.00" xbr="133.01" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="230" keyframe="1" outside="0" occluded="1" xtl="-42.07" ytl="157.00" xbr="133.93" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="231" keyframe="1" outside="0" occluded="1" xtl="-41.73" ytl="157.00" xbr="134.27" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="232" keyframe="1" outside="0" occluded="1" xtl="-42.03" ytl="157.00" xbr="133.97" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="233" keyframe="1" outside="0" occluded="1" xtl="-43.05" ytl="157.00" xbr="132.95" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="234" keyframe="1" outside="0" occluded="1" xtl="-44.87" ytl="157.00" xbr="131.13" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="235" keyframe="1" outside="0" occluded="1" xtl="-47.52" ytl="157.00" xbr="128.48" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="236" keyframe="1" outside="0" occluded="1" xtl="-51.03" ytl="157.00" xbr="124.97" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="237" keyframe="1" outside="0" occluded="1" xtl="-55.41" ytl="157.00" xbr="120.59" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="238" keyframe="1" outside="0" occluded="1" xtl="-60.67" ytl="157.00" xbr="115.33" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="239" keyframe="1" outside="0" occluded="1" xtl="-66.78" ytl="157.00" xbr="109.22" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="240" keyframe="1" outside="0" occluded="1" xtl="-73.70" ytl="157.00" xbr="102.30" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="241" keyframe="1" outside="0" occluded="1" xtl="-81.37" ytl="157.00" xbr="94.63" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="242" keyframe="1" outside="0" occluded="1" xtl="-89.74" ytl="157.00" xbr="86.26" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="243" keyframe="1" outside="0" occluded="1" xtl="-98.72" ytl="157.00" xbr="77.28" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="244" keyframe="1" outside="0" occluded="1" xtl="-108.21" ytl="157.00" xbr="67.79" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="245" keyframe="1" outside="0" occluded="1" xtl="-118.11" ytl="157.00" xbr="57.89" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="246" keyframe="1" outside="0" occluded="1" xtl="-128.31" ytl="157.00" xbr="47.69" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="247" keyframe="1" outside="0" occluded="1" xtl="-138.69" ytl="157.00" xbr="37.31" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="248" keyframe="1" outside="0" occluded="1" xtl="-149.14" ytl="157.00" xbr="26.86" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="249" keyframe="1" outside="0" occluded="1" xtl="-159.52" ytl="157.00" xbr="16.48" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="250" keyframe="1" outside="0" occluded="1" xtl="-169.72" ytl="157.00" xbr="6.28" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="251" keyframe="1" outside="1" occluded="0" xtl="-169.72" ytl="157.00" xbr="6.28" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="350" keyframe="1" outside="0" occluded="0" xtl="-172.89" ytl="157.00" xbr="3.11" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="351" keyframe="1" outside="0" occluded="0" xtl="-164.80" ytl="157.00" xbr="11.20" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="352" keyframe="1" outside="0" occluded="0" xtl="-155.87" ytl="157.00" xbr="20.13" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="353" keyframe="1" outside="0" occluded="0" xtl="-146.16" ytl="157.00" xbr="29.84" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="354" keyframe="1" outside="0" occluded="0" xtl="-135.73" ytl="157.00" xbr="40.27" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="355" keyframe="1" outside="0" occluded="0" xtl="-124.64" ytl="157.00" xbr="51.36" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="356" keyframe="1" outside="0" occluded="0" xtl="-112.99" ytl="157.00" xbr="63.01" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="357" keyframe="1" outside="0" occluded="0" xtl="-100.87" ytl="157.00" xbr="75.13" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="358" keyframe="1" outside="0" occluded="0" xtl="-88.40" ytl="157.00" xbr="87.60" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="359" keyframe="1" outside="0" occluded="0" xtl="-75.69" ytl="157.00" xbr="100.31" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="360" keyframe="1" outside="0" occluded="0" xtl="-62.86" ytl="157.00" xbr="113.14" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="361" keyframe="1" outside="0" occluded="0" xtl="-50.02" ytl="157.00" xbr="125.98" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="362" keyframe="1" outside="0" occluded="0" xtl="-37.31" ytl="157.00" xbr="138.69" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="363" keyframe="1" outside="0" occluded="0" xtl="-24.84" ytl="157.00" xbr="151.16" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="364" keyframe="1" outside="0" occluded="1" xtl="-12.73" ytl="157.00" xbr="163.27" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="365" keyframe="1" outside="0" occluded="1" xtl="-1.07" ytl="157.00" xbr="174.93" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="366" keyframe="1" outside="0" occluded="1" xtl="10.01" ytl="157.00" xbr="186.01" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="367" keyframe="1" outside="0" occluded="1" xtl="20.45" ytl="157.00" xbr="196.45" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="368" keyframe="1" outside="0" occluded="1" xtl="30.16" ytl="157.00" xbr="206.16" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="369" keyframe="1" outside="0" occluded="1" xtl="39.08" ytl="157.00" xbr="215.08" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="370" keyframe="1" outside="0" occluded="1" xtl="47.17" ytl="157.00" xbr="223.17" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="371" keyframe="1" outside="0" occluded="1" xtl="54.40" ytl="157.00" xbr="230.40" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="372" keyframe="1" outside="0" occluded="1" xtl="60.75" ytl="157.00" xbr="236.75" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="373" keyframe="1" outside="0" occluded="1" xtl="66.23" ytl="157.00" xbr="242.23" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="374" keyframe="1" outside="0" occluded="1" xtl="70.87" ytl="157.00" xbr="246.87" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="375" keyframe="1" outside="0" occluded="1" xtl="74.69" ytl="157.00" xbr="250.69" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="376" keyframe="1" outside="0" occluded="1" xtl="77.75" ytl="157.00" xbr="253.75" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="377" keyframe="1" outside="0" occluded="1" xtl="80.12" ytl="157.00" xbr="256.12" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="378" keyframe="1" outside="0" occluded="1" xtl="81.88" ytl="157.00" xbr="257.88" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="379" keyframe="1" outside="0" occluded="1" xtl="83.13" ytl="157.00" xbr="259.13" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="380" keyframe="1" outside="0" occluded="1" xtl="83.96" ytl="157.00" xbr="259.96" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="381" keyframe="1" outside="0" occluded="1" xtl="84.50" ytl="157.00" xbr="260.50" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="382" keyframe="1" outside="0" occluded="1" xtl="84.85" ytl="157.00" xbr="260.85" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="383" keyframe="1" outside="0" occluded="1" xtl="85.15" ytl="157.00" xbr="261.15" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="384" keyframe="1" outside="0" occluded="1" xtl="85.50" ytl="157.00" xbr="261.50" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="385" keyframe="1" outside="0" occluded="1" xtl="86.04" ytl="157.00" xbr="262.04" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="386" keyframe="1" outside="0" occluded="1" xtl="86.87" ytl="157.00" xbr="262.87" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="387" keyframe="1" outside="0" occluded="1" xtl="88.12" ytl="157.00" xbr="264.12" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="388" keyframe="1" outside="0" occluded="1" xtl="89.88" ytl="157.00" xbr="265.88" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="389" keyframe="1" outside="0" occluded="1" xtl="92.25" ytl="157.00" xbr="268.25" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="390" keyframe="1" outside="0" occluded="1" xtl="95.31" ytl="157.00" xbr="271.31" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="391" keyframe="1" outside="0" occluded="1" xtl="99.13" ytl="157.00" xbr="275.13" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="392" keyframe="1" outside="0" occluded="1" xtl="103.77" ytl="157.00" xbr="279.77" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="393" keyframe="1" outside="0" occluded="1" xtl="109.25" ytl="157.00" xbr="285.25" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="394" keyframe="1" outside="0" occluded="1" xtl="115.60" ytl="157.00" xbr="291.60" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="395" keyframe="1" outside="0" occluded="1" xtl="122.83" ytl="157.00" xbr="298.83" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="396" keyframe="1" outside="0" occluded="1" xtl="130.92" ytl="157.00" xbr="306.92" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="397" keyframe="1" outside="0" occluded="1" xtl="139.84" ytl="157.00" xbr="315.84" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="398" keyframe="1" outside="0" occluded="1" xtl="149.55" ytl="157.00" xbr="325.55" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="399" keyframe="1" outside="0" occluded="1" xtl="159.99" ytl="157.00" xbr="335.99" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="400" keyframe="1" outside="0" occluded="1" xtl="171.07" ytl="157.00" xbr="347.07" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="401" keyframe="1" outside="0" occluded="1" xtl="182.73" ytl="157.00" xbr="358.73" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="402" keyframe="1" outside="0" occluded="1" xtl="194.84" ytl="157.00" xbr="370.84" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="403" keyframe="1" outside="0" occluded="1" xtl="207.31" ytl="157.00" xbr="383.31" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="404" keyframe="1" outside="0" occluded="1" xtl="220.02" ytl="157.00" xbr="396.02" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="405" keyframe="1" outside="0" occluded="1" xtl="232.86" ytl="157.00" xbr="408.86" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="406" keyframe="1" outside="0" occluded="1" xtl="245.69" ytl="157.00" xbr="421.69" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="407" keyframe="1" outside="0" occluded="1" xtl="258.40" ytl="157.00" xbr="434.40" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="408" keyframe="1" outside="0" occluded="1" xtl="270.87" ytl="157.00" xbr="446.87" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="409" keyframe="1" outside="0" occluded="1" xtl="282.99" ytl="157.00" xbr="458.99" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="410" keyframe="1" outside="0" occluded="1" xtl="294.64" ytl="157.00" xbr="470.64" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="411" keyframe="1" outside="0" occluded="1" xtl="305.73" ytl="157.00" xbr="481.73" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="412" keyframe="1" outside="0" occluded="1" xtl="316.16" ytl="157.00" xbr="492.16" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="413" keyframe="1" outside="0" occluded="1" xtl="325.87" ytl="157.00" xbr="501.87" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="414" keyframe="1" outside="0" occluded="1" xtl="334.80" ytl="157.00" xbr="510.80" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="415" keyframe="1" outside="0" occluded="1" xtl="342.89" ytl="157.00" xbr="518.89" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="416" keyframe="1" outside="0" occluded="1" xtl="350.12" ytl="157.00" xbr="526.12" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="417" keyframe="1" outside="0" occluded="1" xtl="356.47" ytl="157.00" xbr="532.47" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="418" keyframe="1" outside="0" occluded="1" xtl="361.95" ytl="157.00" xbr="537.95" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="419" keyframe="1" outside="0" occluded="1" xtl="366.58" ytl="157.00" xbr="542.58" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="420" keyframe="1" outside="0" occluded="1" xtl="370.40" ytl="157.00" xbr="546.40" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="421" keyframe="1" outside="0" occluded="1" xtl="373.46" ytl="157.00" xbr="549.46" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="422" keyframe="1" outside="0" occluded="1" xtl="375.83" ytl="157.00" xbr="551.83" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="423" keyframe="1" outside="0" occluded="1" xtl="377.59" ytl="157.00" xbr="553.59" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="424" keyframe="1" outside="0" occluded="1" xtl="378.84" ytl="157.00" xbr="554.84" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="425" keyframe="1" outside="0" occluded="1" xtl="379.68" ytl="157.00" xbr="555.68" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="426" keyframe="1" outside="0" occluded="1" xtl="380.21" ytl="157.00" xbr="556.21" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="427" keyframe="1" outside="0" occluded="1" xtl="380.57" ytl="157.00" xbr="556.57" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="428" keyframe="1" outside="0" occluded="1" xtl="380.86" ytl="157.00" xbr="556.86" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="429" keyframe="1" outside="0" occluded="1" xtl="381.22" ytl="157.00" xbr="557.22" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="430" keyframe="1" outside="0" occluded="1" xtl="381.75" ytl="157.00" xbr="557.75" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="431" keyframe="1" outside="0" occluded="1" xtl="382.59" ytl="157.00" xbr="558.59" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="432" keyframe="1" outside="0" occluded="1" xtl="383.84" ytl="157.00" xbr="559.84" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="433" keyframe="1" outside="0" occluded="1" xtl="385.60" ytl="157.00" xbr="561.60" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="434" keyframe="1" outside="0" occluded="1" xtl="387.97" ytl="157.00" xbr="563.97" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="435" keyframe="1" outside="0" occluded="1" xtl="391.03" ytl="157.00" xbr="567.03" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="436" keyframe="1" outside="0" occluded="1" xtl="394.85" ytl="157.00" xbr="570.85" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="437" keyframe="1" outside="0" occluded="1" xtl="399.48" ytl="157.00" xbr="575.48" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="438" keyframe="1" outside="0" occluded="1" xtl="404.96" ytl="157.00" xbr="580.96" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="439" keyframe="1" outside="0" occluded="1" xtl="411.31" ytl="157.00" xbr="587.31" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="440" keyframe="1" outside="0" occluded="1" xtl="418.54" ytl="157.00" xbr="594.54" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="441" keyframe="1" outside="0" occluded="1" xtl="426.63" ytl="157.00" xbr="602.63" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="442" keyframe="1" outside="0" occluded="1" xtl="435.55" ytl="157.00" xbr="611.55" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="443" keyframe="1" outside="0" occluded="1" xtl="445.26" ytl="157.00" xbr="621.26" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="444" keyframe="1" outside="0" occluded="1" xtl="455.70" ytl="157.00" xbr="631.70" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="445" keyframe="1" outside="0" occluded="0" xtl="466.79" ytl="157.00" xbr="642.79" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="446" keyframe="1" outside="0" occluded="0" xtl="478.44" ytl="157.00" xbr="654.44" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="447" keyframe="1" outside="0" occluded="0" xtl="490.55" ytl="157.00" xbr="666.55" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="448" keyframe="1" outside="0" occluded="0" xtl="503.02" ytl="157.00" xbr="679.02" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="449" keyframe="1" outside="0" occluded="0" xtl="515.74" ytl="157.00" xbr="691.74" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="450" keyframe="1" outside="0" occluded="0" xtl="528.57" ytl="157.00" xbr="704.57" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="451" keyframe="1" outside="0" occluded="0" xtl="541.41" ytl="157.00" xbr="717.41" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="452" keyframe="1" outside="0" occluded="0" xtl="554.12" ytl="157.00" xbr="730.12" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="453" keyframe="1" outside="0" occluded="0" xtl="566.59" ytl="157.00" xbr="742.59" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="454" keyframe="1" outside="0" occluded="0" xtl="578.70" ytl="157.00" xbr="754.70" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="455" keyframe="1" outside="0" occluded="0" xtl="590.35" ytl="157.00" xbr="766.35" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="456" keyframe="1" outside="0" occluded="0" xtl="601.44" ytl="157.00" xbr="777.44" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="457" keyframe="1" outside="0" occluded="0" xtl="611.88" ytl="157.00" xbr="787.88" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="458" keyframe="1" outside="0" occluded="0" xtl="621.59" ytl="157.00" xbr="797.59" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="459" keyframe="1" outside="0" occluded="0" xtl="630.51" ytl="157.00" xbr="806.51" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="460" keyframe="1" outside="0" occluded="0" xtl="638.60" ytl="157.00" xbr="814.60" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="461" keyframe="1" outside="1" occluded="0" xtl="638.60" ytl="157.00" xbr="814.60" ybr="406.00" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
  </track>
  <track id="7" label="face" source="manual" group_id="4">
    <box frame="127" keyframe="1" outside="0" occluded="0" xtl="-46.01" ytl="178.50" xbr="1.49" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="128" keyframe="1" outside="0" occluded="0" xtl="-38.18" ytl="178.50" xbr="9.32" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="129" keyframe="1" outside="0" occluded="0" xtl="-29.63" ytl="178.50" xbr="17.87" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="130" keyframe="1" outside="0" occluded="0" xtl="-20.43" ytl="178.50" xbr="27.07" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="131" keyframe="1" outside="0" occluded="0" xtl="-10.66" ytl="178.50" xbr="36.84" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="132" keyframe="1" outside="0" occluded="0" xtl="-0.43" ytl="178.50" xbr="47.07" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="133" keyframe="1" outside="0" occluded="0" xtl="10.16" ytl="178.50" xbr="57.66" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="134" keyframe="1" outside="0" occluded="0" xtl="20.99" ytl="178.50" xbr="68.49" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="135" keyframe="1" outside="0" occluded="0" xtl="31.94" ytl="178.50" xbr="79.44" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="136" keyframe="1" outside="0" occluded="0" xtl="42.89" ytl="178.50" xbr="90.39" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="137" keyframe="1" outside="0" occluded="0" xtl="53.72" ytl="178.50" xbr="101.22" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="138" keyframe="1" outside="0" occluded="1" xtl="64.30" ytl="178.50" xbr="111.80" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="139" keyframe="1" outside="0" occluded="1" xtl="74.53" ytl="178.50" xbr="122.03" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="140" keyframe="1" outside="0" occluded="1" xtl="84.30" ytl="178.50" xbr="131.80" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="141" keyframe="1" outside="0" occluded="1" xtl="93.50" ytl="178.50" xbr="141.00" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="142" keyframe="1" outside="0" occluded="1" xtl="102.06" ytl="178.50" xbr="149.56" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="143" keyframe="1" outside="0" occluded="1" xtl="109.88" ytl="178.50" xbr="157.38" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="144" keyframe="1" outside="0" occluded="1" xtl="116.92" ytl="178.50" xbr="164.42" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="145" keyframe="1" outside="0" occluded="1" xtl="123.13" ytl="178.50" xbr="170.63" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="146" keyframe="1" outside="0" occluded="1" xtl="128.47" ytl="178.50" xbr="175.97" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="147" keyframe="1" outside="0" occluded="1" xtl="132.94" ytl="178.50" xbr="180.44" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="148" keyframe="1" outside="0" occluded="1" xtl="136.54" ytl="178.50" xbr="184.04" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="149" keyframe="1" outside="0" occluded="1" xtl="139.29" ytl="178.50" xbr="186.79" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="150" keyframe="1" outside="0" occluded="1" xtl="141.22" ytl="178.50" xbr="188.72" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="151" keyframe="1" outside="0" occluded="1" xtl="142.40" ytl="178.50" xbr="189.90" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="152" keyframe="1" outside="0" occluded="1" xtl="142.88" ytl="178.50" xbr="190.38" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="153" keyframe="1" outside="0" occluded="1" xtl="142.76" ytl="178.50" xbr="190.26" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="154" keyframe="1" outside="0" occluded="1" xtl="142.13" ytl="178.50" xbr="189.63" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="155" keyframe="1" outside="0" occluded="1" xtl="141.08" ytl="178.50" xbr="188.58" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="156" keyframe="1" outside="0" occluded="1" xtl="139.73" ytl="178.50" xbr="187.23" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="157" keyframe="1" outside="0" occluded="1" xtl="138.20" ytl="178.50" xbr="185.70" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="158" keyframe="1" outside="0" occluded="1" xtl="136.61" ytl="178.50" xbr="184.11" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="159" keyframe="1" outside="0" occluded="1" xtl="135.08" ytl="178.50" xbr="182.58" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="160" keyframe="1" outside="0" occluded="1" xtl="133.73" ytl="178.50" xbr="181.23" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="161" keyframe="1" outside="0" occluded="1" xtl="132.69" ytl="178.50" xbr="180.19" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="162" keyframe="1" outside="0" occluded="1" xtl="132.05" ytl="178.50" xbr="179.55" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="163" keyframe="1" outside="0" occluded="1" xtl="131.93" ytl="178.50" xbr="179.43" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="164" keyframe="1" outside="0" occluded="1" xtl="132.41" ytl="178.50" xbr="179.91" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="165" keyframe="1" outside="0" occluded="1" xtl="133.59" ytl="178.50" xbr="181.09" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="166" keyframe="1" outside="0" occluded="1" xtl="135.53" ytl="178.50" xbr="183.03" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="167" keyframe="1" outside="0" occluded="1" xtl="138.27" ytl="178.50" xbr="185.77" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="168" keyframe="1" outside="0" occluded="1" xtl="141.87" ytl="178.50" xbr="189.37" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="169" keyframe="1" outside="0" occluded="1" xtl="146.34" ytl="178.50" xbr="193.84" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="170" keyframe="1" outside="0" occluded="1" xtl="182.18" ytl="178.50" xbr="229.68" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="171" keyframe="1" outside="0" occluded="1" xtl="179.54" ytl="178.50" xbr="227.04" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="172" keyframe="1" outside="0" occluded="1" xtl="177.72" ytl="178.50" xbr="225.22" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="173" keyframe="1" outside="0" occluded="1" xtl="176.69" ytl="178.50" xbr="224.19" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="174" keyframe="1" outside="0" occluded="1" xtl="176.39" ytl="178.50" xbr="223.89" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="175" keyframe="1" outside="0" occluded="1" xtl="176.74" ytl="178.50" xbr="224.24" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="176" keyframe="1" outside="0" occluded="1" xtl="177.65" ytl="178.50" xbr="225.15" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="177" keyframe="1" outside="0" occluded="1" xtl="179.03" ytl="178.50" xbr="226.53" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="178" keyframe="1" outside="0" occluded="1" xtl="180.76" ytl="178.50" xbr="228.26" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="179" keyframe="1" outside="0" occluded="1" xtl="182.74" ytl="178.50" xbr="230.24" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="180" keyframe="1" outside="0" occluded="1" xtl="184.83" ytl="178.50" xbr="232.33" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="181" keyframe="1" outside="0" occluded="1" xtl="186.93" ytl="178.50" xbr="234.43" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="182" keyframe="1" outside="0" occluded="1" xtl="188.90" ytl="178.50" xbr="236.40" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="183" keyframe="1" outside="0" occluded="1" xtl="190.64" ytl="178.50" xbr="238.14" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="184" keyframe="1" outside="0" occluded="1" xtl="192.01" ytl="178.50" xbr="239.51" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="185" keyframe="1" outside="0" occluded="1" xtl="192.93" ytl="178.50" xbr="240.43" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="186" keyframe="1" outside="0" occluded="1" xtl="193.27" ytl="178.50" xbr="240.77" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="187" keyframe="1" outside="0" occluded="1" xtl="192.97" ytl="178.50" xbr="240.47" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="188" keyframe="1" outside="0" occluded="1" xtl="191.95" ytl="178.50" xbr="239.45" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="189" keyframe="1" outside="0" occluded="1" xtl="190.13" ytl="178.50" xbr="237.63" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="190" keyframe="1" outside="0" occluded="1" xtl="187.48" ytl="178.50" xbr="234.98" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="191" keyframe="1" outside="0" occluded="1" xtl="183.97" ytl="178.50" xbr="231.47" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="192" keyframe="1" outside="0" occluded="1" xtl="179.59" ytl="178.50" xbr="227.09" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="193" keyframe="1" outside="0" occluded="1" xtl="174.33" ytl="178.50" xbr="221.83" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="194" keyframe="1" outside="0" occluded="1" xtl="168.22" ytl="178.50" xbr="215.72" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="195" keyframe="1" outside="0" occluded="1" xtl="161.30" ytl="178.50" xbr="208.80" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="196" keyframe="1" outside="0" occluded="1" xtl="153.63" ytl="178.50" xbr="201.13" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="197" keyframe="1" outside="0" occluded="1" xtl="145.26" ytl="178.50" xbr="192.76" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="198" keyframe="1" outside="0" occluded="1" xtl="136.28" ytl="178.50" xbr="183.78" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="199" keyframe="1" outside="0" occluded="1" xtl="126.79" ytl="178.50" xbr="174.29" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="200" keyframe="1" outside="0" occluded="1" xtl="116.89" ytl="178.50" xbr="164.39" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="201" keyframe="1" outside="0" occluded="1" xtl="106.69" ytl="178.50" xbr="154.19" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="202" keyframe="1" outside="0" occluded="1" xtl="96.31" ytl="178.50" xbr="143.81" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="203" keyframe="1" outside="0" occluded="1" xtl="85.86" ytl="178.50" xbr="133.36" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="204" keyframe="1" outside="0" occluded="1" xtl="75.48" ytl="178.50" xbr="122.98" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="205" keyframe="1" outside="0" occluded="1" xtl="65.28" ytl="178.50" xbr="112.78" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="206" keyframe="1" outside="0" occluded="1" xtl="55.37" ytl="178.50" xbr="102.87" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="207" keyframe="1" outside="0" occluded="1" xtl="45.88" ytl="178.50" xbr="93.38" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="208" keyframe="1" outside="0" occluded="1" xtl="36.91" ytl="178.50" xbr="84.41" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="209" keyframe="1" outside="0" occluded="1" xtl="28.54" ytl="178.50" xbr="76.04" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="210" keyframe="1" outside="0" occluded="1" xtl="20.86" ytl="178.50" xbr="68.36" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="211" keyframe="1" outside="0" occluded="1" xtl="13.94" ytl="178.50" xbr="61.44" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="212" keyframe="1" outside="0" occluded="1" xtl="7.84" ytl="178.50" xbr="55.34" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="213" keyframe="1" outside="0" occluded="1" xtl="2.58" ytl="178.50" xbr="50.08" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="214" keyframe="1" outside="0" occluded="1" xtl="-1.81" ytl="178.50" xbr="45.69" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="215" keyframe="1" outside="0" occluded="1" xtl="-5.32" ytl="178.50" xbr="42.18" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="216" keyframe="1" outside="0" occluded="1" xtl="-7.96" ytl="178.50" xbr="39.54" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="217" keyframe="1" outside="0" occluded="1" xtl="-9.78" ytl="178.50" xbr="37.72" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="218" keyframe="1" outside="0" occluded="1" xtl="-10.81" ytl="178.50" xbr="36.69" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="219" keyframe="1" outside="0" occluded="1" xtl="-11.11" ytl="178.50" xbr="36.39" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="220" keyframe="1" outside="0" occluded="1" xtl="-10.76" ytl="178.50" xbr="36.74" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="221" keyframe="1" outside="0" occluded="1" xtl="-9.85" ytl="178.50" xbr="37.65" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="222" keyframe="1" outside="0" occluded="1" xtl="-8.47" ytl="178.50" xbr="39.03" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="223" keyframe="1" outside="0" occluded="1" xtl="-6.74" ytl="178.50" xbr="40.76" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="224" keyframe="1" outside="0" occluded="1" xtl="-4.76" ytl="178.50" xbr="42.74" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="225" keyframe="1" outside="0" occluded="1" xtl="-2.67" ytl="178.50" xbr="44.83" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="226" keyframe="1" outside="0" occluded="1" xtl="-0.57" ytl="178.50" xbr="46.93" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="227" keyframe="1" outside="0" occluded="1" xtl="1.40" ytl="178.50" xbr="48.90" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="228" keyframe="1" outside="0" occluded="1" xtl="3.14" ytl="178.50" xbr="50.64" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="229" keyframe="1" outside="0" occluded="1" xtl="4.51" ytl="178.50" xbr="52.01" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="230" keyframe="1" outside="0" occluded="1" xtl="5.43" ytl="178.50" xbr="52.93" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="231" keyframe="1" outside="0" occluded="1" xtl="5.77" ytl="178.50" xbr="53.27" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="232" keyframe="1" outside="0" occluded="1" xtl="5.47" ytl="178.50" xbr="52.97" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="233" keyframe="1" outside="0" occluded="1" xtl="4.45" ytl="178.50" xbr="51.95" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="234" keyframe="1" outside="0" occluded="1" xtl="2.63" ytl="178.50" xbr="50.13" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="235" keyframe="1" outside="0" occluded="1" xtl="-0.02" ytl="178.50" xbr="47.48" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="236" keyframe="1" outside="0" occluded="1" xtl="-3.53" ytl="178.50" xbr="43.97" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="237" keyframe="1" outside="0" occluded="1" xtl="-7.91" ytl="178.50" xbr="39.59" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="238" keyframe="1" outside="0" occluded="1" xtl="-13.17" ytl="178.50" xbr="34.33" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="239" keyframe="1" outside="0" occluded="1" xtl="-19.28" ytl="178.50" xbr="28.22" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="240" keyframe="1" outside="0" occluded="1" xtl="-26.20" ytl="178.50" xbr="21.30" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="241" keyframe="1" outside="0" occluded="1" xtl="-33.87" ytl="178.50" xbr="13.63" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="242" keyframe="1" outside="0" occluded="1" xtl="-42.24" ytl="178.50" xbr="5.26" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="243" keyframe="1" outside="1" occluded="0" xtl="-42.24" ytl="178.50" xbr="5.26" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="355" keyframe="1" outside="0" occluded="0" xtl="-43.64" ytl="178.50" xbr="3.86" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="356" keyframe="1" outside="0" occluded="0" xtl="-31.99" ytl="178.50" xbr="15.51" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="357" keyframe="1" outside="0" occluded="0" xtl="-19.87" ytl="178.50" xbr="27.63" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="358" keyframe="1" outside="0" occluded="0" xtl="-7.40" ytl="178.50" xbr="40.10" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="359" keyframe="1" outside="0" occluded="0" xtl="5.31" ytl="178.50" xbr="52.81" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="360" keyframe="1" outside="0" occluded="0" xtl="18.14" ytl="178.50" xbr="65.64" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="361" keyframe="1" outside="0" occluded="0" xtl="30.98" ytl="178.50" xbr="78.48" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="362" keyframe="1" outside="0" occluded="0" xtl="43.69" ytl="178.50" xbr="91.19" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="363" keyframe="1" outside="0" occluded="0" xtl="56.16" ytl="178.50" xbr="103.66" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="364" keyframe="1" outside="0" occluded="1" xtl="68.27" ytl="178.50" xbr="115.77" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="365" keyframe="1" outside="0" occluded="1" xtl="79.93" ytl="178.50" xbr="127.43" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="366" keyframe="1" outside="0" occluded="1" xtl="91.01" ytl="178.50" xbr="138.51" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="367" keyframe="1" outside="0" occluded="1" xtl="101.45" ytl="178.50" xbr="148.95" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="368" keyframe="1" outside="0" occluded="1" xtl="111.16" ytl="178.50" xbr="158.66" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="369" keyframe="1" outside="0" occluded="1" xtl="120.08" ytl="178.50" xbr="167.58" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="370" keyframe="1" outside="0" occluded="1" xtl="128.17" ytl="178.50" xbr="175.67" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="371" keyframe="1" outside="0" occluded="1" xtl="135.40" ytl="178.50" xbr="182.90" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="372" keyframe="1" outside="0" occluded="1" xtl="141.75" ytl="178.50" xbr="189.25" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="373" keyframe="1" outside="0" occluded="1" xtl="147.23" ytl="178.50" xbr="194.73" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="374" keyframe="1" outside="0" occluded="1" xtl="151.87" ytl="178.50" xbr="199.37" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="375" keyframe="1" outside="0" occluded="1" xtl="155.69" ytl="178.50" xbr="203.19" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="376" keyframe="1" outside="0" occluded="1" xtl="158.75" ytl="178.50" xbr="206.25" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="377" keyframe="1" outside="0" occluded="1" xtl="161.12" ytl="178.50" xbr="208.62" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="378" keyframe="1" outside="0" occluded="1" xtl="162.88" ytl="178.50" xbr="210.38" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="379" keyframe="1" outside="0" occluded="1" xtl="164.13" ytl="178.50" xbr="211.63" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="380" keyframe="1" outside="0" occluded="1" xtl="164.96" ytl="178.50" xbr="212.46" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="381" keyframe="1" outside="0" occluded="1" xtl="165.50" ytl="178.50" xbr="213.00" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="382" keyframe="1" outside="0" occluded="1" xtl="165.85" ytl="178.50" xbr="213.35" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="383" keyframe="1" outside="0" occluded="1" xtl="166.15" ytl="178.50" xbr="213.65" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="384" keyframe="1" outside="0" occluded="1" xtl="166.50" ytl="178.50" xbr="214.00" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="385" keyframe="1" outside="0" occluded="1" xtl="167.04" ytl="178.50" xbr="214.54" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="386" keyframe="1" outside="0" occluded="1" xtl="167.87" ytl="178.50" xbr="215.37" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="387" keyframe="1" outside="0" occluded="1" xtl="169.12" ytl="178.50" xbr="216.62" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="388" keyframe="1" outside="0" occluded="1" xtl="170.88" ytl="178.50" xbr="218.38" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="389" keyframe="1" outside="0" occluded="1" xtl="173.25" ytl="178.50" xbr="220.75" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="390" keyframe="1" outside="0" occluded="1" xtl="176.31" ytl="178.50" xbr="223.81" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="391" keyframe="1" outside="0" occluded="1" xtl="180.13" ytl="178.50" xbr="227.63" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="392" keyframe="1" outside="0" occluded="1" xtl="184.77" ytl="178.50" xbr="232.27" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="393" keyframe="1" outside="0" occluded="1" xtl="190.25" ytl="178.50" xbr="237.75" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="394" keyframe="1" outside="0" occluded="1" xtl="196.60" ytl="178.50" xbr="244.10" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="395" keyframe="1" outside="0" occluded="1" xtl="203.83" ytl="178.50" xbr="251.33" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="396" keyframe="1" outside="0" occluded="1" xtl="211.92" ytl="178.50" xbr="259.42" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="397" keyframe="1" outside="0" occluded="1" xtl="220.84" ytl="178.50" xbr="268.34" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="398" keyframe="1" outside="0" occluded="1" xtl="230.55" ytl="178.50" xbr="278.05" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="399" keyframe="1" outside="0" occluded="1" xtl="240.99" ytl="178.50" xbr="288.49" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="400" keyframe="1" outside="0" occluded="1" xtl="252.07" ytl="178.50" xbr="299.57" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="401" keyframe="1" outside="0" occluded="1" xtl="263.73" ytl="178.50" xbr="311.23" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="402" keyframe="1" outside="0" occluded="1" xtl="275.84" ytl="178.50" xbr="323.34" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="403" keyframe="1" outside="0" occluded="1" xtl="288.31" ytl="178.50" xbr="335.81" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="404" keyframe="1" outside="0" occluded="1" xtl="301.02" ytl="178.50" xbr="348.52" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="405" keyframe="1" outside="0" occluded="1" xtl="313.86" ytl="178.50" xbr="361.36" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="406" keyframe="1" outside="0" occluded="1" xtl="326.69" ytl="178.50" xbr="374.19" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="407" keyframe="1" outside="0" occluded="1" xtl="339.40" ytl="178.50" xbr="386.90" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="408" keyframe="1" outside="0" occluded="1" xtl="351.87" ytl="178.50" xbr="399.37" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="409" keyframe="1" outside="0" occluded="1" xtl="363.99" ytl="178.50" xbr="411.49" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="410" keyframe="1" outside="0" occluded="1" xtl="375.64" ytl="178.50" xbr="423.14" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="411" keyframe="1" outside="0" occluded="1" xtl="386.73" ytl="178.50" xbr="434.23" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="412" keyframe="1" outside="0" occluded="1" xtl="397.16" ytl="178.50" xbr="444.66" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="413" keyframe="1" outside="0" occluded="1" xtl="406.87" ytl="178.50" xbr="454.37" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="414" keyframe="1" outside="0" occluded="1" xtl="415.80" ytl="178.50" xbr="463.30" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="415" keyframe="1" outside="0" occluded="1" xtl="423.89" ytl="178.50" xbr="471.39" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="416" keyframe="1" outside="0" occluded="1" xtl="431.12" ytl="178.50" xbr="478.62" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="417" keyframe="1" outside="0" occluded="1" xtl="437.47" ytl="178.50" xbr="484.97" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="418" keyframe="1" outside="0" occluded="1" xtl="442.95" ytl="178.50" xbr="490.45" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="419" keyframe="1" outside="0" occluded="1" xtl="447.58" ytl="178.50" xbr="495.08" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="420" keyframe="1" outside="0" occluded="1" xtl="451.40" ytl="178.50" xbr="498.90" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="421" keyframe="1" outside="0" occluded="1" xtl="454.46" ytl="178.50" xbr="501.96" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="422" keyframe="1" outside="0" occluded="1" xtl="456.83" ytl="178.50" xbr="504.33" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="423" keyframe="1" outside="0" occluded="1" xtl="458.59" ytl="178.50" xbr="506.09" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="424" keyframe="1" outside="0" occluded="1" xtl="459.84" ytl="178.50" xbr="507.34" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="425" keyframe="1" outside="0" occluded="1" xtl="460.68" ytl="178.50" xbr="508.18" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="426" keyframe="1" outside="0" occluded="1" xtl="461.21" ytl="178.50" xbr="508.71" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="427" keyframe="1" outside="0" occluded="1" xtl="461.57" ytl="178.50" xbr="509.07" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="428" keyframe="1" outside="0" occluded="1" xtl="461.86" ytl="178.50" xbr="509.36" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="429" keyframe="1" outside="0" occluded="1" xtl="462.22" ytl="178.50" xbr="509.72" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="430" keyframe="1" outside="0" occluded="1" xtl="462.75" ytl="178.50" xbr="510.25" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="431" keyframe="1" outside="0" occluded="1" xtl="463.59" ytl="178.50" xbr="511.09" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="432" keyframe="1" outside="0" occluded="1" xtl="464.84" ytl="178.50" xbr="512.34" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="433" keyframe="1" outside="0" occluded="1" xtl="466.60" ytl="178.50" xbr="514.10" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="434" keyframe="1" outside="0" occluded="1" xtl="468.97" ytl="178.50" xbr="516.47" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="435" keyframe="1" outside="0" occluded="1" xtl="472.03" ytl="178.50" xbr="519.53" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="436" keyframe="1" outside="0" occluded="1" xtl="475.85" ytl="178.50" xbr="523.35" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="437" keyframe="1" outside="0" occluded="1" xtl="480.48" ytl="178.50" xbr="527.98" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="438" keyframe="1" outside="0" occluded="1" xtl="485.96" ytl="178.50" xbr="533.46" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="439" keyframe="1" outside="0" occluded="1" xtl="492.31" ytl="178.50" xbr="539.81" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="440" keyframe="1" outside="0" occluded="1" xtl="499.54" ytl="178.50" xbr="547.04" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="441" keyframe="1" outside="0" occluded="1" xtl="507.63" ytl="178.50" xbr="555.13" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="442" keyframe="1" outside="0" occluded="1" xtl="516.55" ytl="178.50" xbr="564.05" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="443" keyframe="1" outside="0" occluded="1" xtl="526.26" ytl="178.50" xbr="573.76" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="444" keyframe="1" outside="0" occluded="1" xtl="536.70" ytl="178.50" xbr="584.20" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="445" keyframe="1" outside="0" occluded="0" xtl="547.79" ytl="178.50" xbr="595.29" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="446" keyframe="1" outside="0" occluded="0" xtl="559.44" ytl="178.50" xbr="606.94" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="447" keyframe="1" outside="0" occluded="0" xtl="571.55" ytl="178.50" xbr="619.05" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="448" keyframe="1" outside="0" occluded="0" xtl="584.02" ytl="178.50" xbr="631.52" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="449" keyframe="1" outside="0" occluded="0" xtl="596.74" ytl="178.50" xbr="644.24" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="450" keyframe="1" outside="0" occluded="0" xtl="609.57" ytl="178.50" xbr="657.07" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="451" keyframe="1" outside="0" occluded="0" xtl="622.41" ytl="178.50" xbr="669.91" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="452" keyframe="1" outside="0" occluded="0" xtl="635.12" ytl="178.50" xbr="682.62" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
    <box frame="453" keyframe="1" outside="1" occluded="0" xtl="635.12" ytl="178.50" xbr="682.62" ybr="238.50" z_order="0">
      <attribute name="person_id">4</attribute>
    </box>
  </track>
  <track id="8" label="body" source="manual" group_id="5">
    <box frame="371" keyframe="1" outside="0" occluded="0" xtl="637.43" ytl="152.28" xbr="820.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="372" keyframe="1" outside="0" occluded="0" xtl="629.76" ytl="152.28" xbr="812.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="373" keyframe="1" outside="0" occluded="0" xtl="622.09" ytl="152.28" xbr="805.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="374" keyframe="1" outside="0" occluded="0" xtl="614.43" ytl="152.28" xbr="797.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="375" keyframe="1" outside="0" occluded="0" xtl="606.76" ytl="152.28" xbr="789.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="376" keyframe="1" outside="0" occluded="0" xtl="599.09" ytl="152.28" xbr="782.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="377" keyframe="1" outside="0" occluded="0" xtl="591.43" ytl="152.28" xbr="774.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="378" keyframe="1" outside="0" occluded="0" xtl="583.76" ytl="152.28" xbr="766.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="379" keyframe="1" outside="0" occluded="0" xtl="576.09" ytl="152.28" xbr="759.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="380" keyframe="1" outside="0" occluded="0" xtl="568.43" ytl="152.28" xbr="751.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="381" keyframe="1" outside="0" occluded="0" xtl="560.76" ytl="152.28" xbr="743.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="382" keyframe="1" outside="0" occluded="0" xtl="553.09" ytl="152.28" xbr="736.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="383" keyframe="1" outside="0" occluded="0" xtl="545.43" ytl="152.28" xbr="728.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="384" keyframe="1" outside="0" occluded="0" xtl="537.76" ytl="152.28" xbr="720.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="385" keyframe="1" outside="0" occluded="0" xtl="530.09" ytl="152.28" xbr="713.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="386" keyframe="1" outside="0" occluded="0" xtl="522.43" ytl="152.28" xbr="705.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="387" keyframe="1" outside="0" occluded="0" xtl="514.76" ytl="152.28" xbr="697.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="388" keyframe="1" outside="0" occluded="0" xtl="507.09" ytl="152.28" xbr="690.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="389" keyframe="1" outside="0" occluded="0" xtl="499.43" ytl="152.28" xbr="682.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="390" keyframe="1" outside="0" occluded="0" xtl="491.76" ytl="152.28" xbr="674.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="391" keyframe="1" outside="0" occluded="0" xtl="484.09" ytl="152.28" xbr="667.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="392" keyframe="1" outside="0" occluded="0" xtl="476.43" ytl="152.28" xbr="659.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="393" keyframe="1" outside="0" occluded="0" xtl="468.76" ytl="152.28" xbr="651.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="394" keyframe="1" outside="0" occluded="0" xtl="461.09" ytl="152.28" xbr="644.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="395" keyframe="1" outside="0" occluded="1" xtl="453.43" ytl="152.28" xbr="636.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="396" keyframe="1" outside="0" occluded="1" xtl="445.76" ytl="152.28" xbr="628.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="397" keyframe="1" outside="0" occluded="1" xtl="438.09" ytl="152.28" xbr="621.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="398" keyframe="1" outside="0" occluded="1" xtl="430.43" ytl="152.28" xbr="613.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="399" keyframe="1" outside="0" occluded="1" xtl="422.76" ytl="152.28" xbr="605.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="400" keyframe="1" outside="0" occluded="1" xtl="415.09" ytl="152.28" xbr="598.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="401" keyframe="1" outside="0" occluded="1" xtl="407.43" ytl="152.28" xbr="590.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="402" keyframe="1" outside="0" occluded="1" xtl="399.76" ytl="152.28" xbr="582.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="403" keyframe="1" outside="0" occluded="1" xtl="392.09" ytl="152.28" xbr="575.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="404" keyframe="1" outside="0" occluded="1" xtl="384.43" ytl="152.28" xbr="567.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="405" keyframe="1" outside="0" occluded="1" xtl="376.76" ytl="152.28" xbr="559.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="406" keyframe="1" outside="0" occluded="1" xtl="369.09" ytl="152.28" xbr="552.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="407" keyframe="1" outside="0" occluded="1" xtl="361.43" ytl="152.28" xbr="544.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="408" keyframe="1" outside="0" occluded="1" xtl="353.76" ytl="152.28" xbr="536.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="409" keyframe="1" outside="0" occluded="1" xtl="346.09" ytl="152.28" xbr="529.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="410" keyframe="1" outside="0" occluded="1" xtl="338.43" ytl="152.28" xbr="521.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="411" keyframe="1" outside="0" occluded="1" xtl="330.76" ytl="152.28" xbr="513.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="412" keyframe="1" outside="0" occluded="1" xtl="323.09" ytl="152.28" xbr="506.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="413" keyframe="1" outside="0" occluded="1" xtl="315.43" ytl="152.28" xbr="498.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="414" keyframe="1" outside="0" occluded="1" xtl="307.76" ytl="152.28" xbr="490.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="415" keyframe="1" outside="0" occluded="1" xtl="300.09" ytl="152.28" xbr="483.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="416" keyframe="1" outside="0" occluded="1" xtl="292.43" ytl="152.28" xbr="475.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="417" keyframe="1" outside="0" occluded="1" xtl="284.76" ytl="152.28" xbr="467.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="418" keyframe="1" outside="0" occluded="1" xtl="277.09" ytl="152.28" xbr="460.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="419" keyframe="1" outside="0" occluded="1" xtl="269.43" ytl="152.28" xbr="452.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="420" keyframe="1" outside="0" occluded="1" xtl="261.76" ytl="152.28" xbr="444.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="421" keyframe="1" outside="0" occluded="1" xtl="254.09" ytl="152.28" xbr="437.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="422" keyframe="1" outside="0" occluded="1" xtl="246.43" ytl="152.28" xbr="429.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="423" keyframe="1" outside="0" occluded="1" xtl="238.76" ytl="152.28" xbr="421.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="424" keyframe="1" outside="0" occluded="1" xtl="231.09" ytl="152.28" xbr="414.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="425" keyframe="1" outside="0" occluded="1" xtl="223.43" ytl="152.28" xbr="406.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="426" keyframe="1" outside="0" occluded="1" xtl="215.76" ytl="152.28" xbr="398.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="427" keyframe="1" outside="0" occluded="1" xtl="208.09" ytl="152.28" xbr="391.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="428" keyframe="1" outside="0" occluded="1" xtl="200.43" ytl="152.28" xbr="383.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="429" keyframe="1" outside="0" occluded="1" xtl="192.76" ytl="152.28" xbr="375.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="430" keyframe="1" outside="0" occluded="1" xtl="185.09" ytl="152.28" xbr="368.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="431" keyframe="1" outside="0" occluded="1" xtl="177.43" ytl="152.28" xbr="360.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="432" keyframe="1" outside="0" occluded="1" xtl="169.76" ytl="152.28" xbr="352.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="433" keyframe="1" outside="0" occluded="1" xtl="162.09" ytl="152.28" xbr="345.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="434" keyframe="1" outside="0" occluded="1" xtl="154.43" ytl="152.28" xbr="337.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="435" keyframe="1" outside="0" occluded="1" xtl="146.76" ytl="152.28" xbr="329.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="436" keyframe="1" outside="0" occluded="1" xtl="139.09" ytl="152.28" xbr="322.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="437" keyframe="1" outside="0" occluded="1" xtl="131.43" ytl="152.28" xbr="314.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="438" keyframe="1" outside="0" occluded="1" xtl="123.76" ytl="152.28" xbr="306.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="439" keyframe="1" outside="0" occluded="1" xtl="116.09" ytl="152.28" xbr="299.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="440" keyframe="1" outside="0" occluded="1" xtl="108.43" ytl="152.28" xbr="291.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="441" keyframe="1" outside="0" occluded="1" xtl="100.76" ytl="152.28" xbr="283.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="442" keyframe="1" outside="0" occluded="1" xtl="93.09" ytl="152.28" xbr="276.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="443" keyframe="1" outside="0" occluded="1" xtl="85.43" ytl="152.28" xbr="268.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="444" keyframe="1" outside="0" occluded="1" xtl="77.76" ytl="152.28" xbr="260.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="445" keyframe="1" outside="0" occluded="1" xtl="70.09" ytl="152.28" xbr="253.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="446" keyframe="1" outside="0" occluded="1" xtl="62.43" ytl="152.28" xbr="245.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="447" keyframe="1" outside="0" occluded="1" xtl="54.76" ytl="152.28" xbr="237.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="448" keyframe="1" outside="0" occluded="1" xtl="47.09" ytl="152.28" xbr="230.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="449" keyframe="1" outside="0" occluded="1" xtl="39.43" ytl="152.28" xbr="222.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="450" keyframe="1" outside="0" occluded="1" xtl="31.76" ytl="152.28" xbr="214.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="451" keyframe="1" outside="0" occluded="1" xtl="24.09" ytl="152.28" xbr="207.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="452" keyframe="1" outside="0" occluded="1" xtl="16.43" ytl="152.28" xbr="199.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="453" keyframe="1" outside="0" occluded="1" xtl="8.76" ytl="152.28" xbr="191.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="454" keyframe="1" outside="0" occluded="1" xtl="1.09" ytl="152.28" xbr="184.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="455" keyframe="1" outside="0" occluded="1" xtl="-6.57" ytl="152.28" xbr="176.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="456" keyframe="1" outside="0" occluded="1" xtl="-14.24" ytl="152.28" xbr="168.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="457" keyframe="1" outside="0" occluded="0" xtl="-21.91" ytl="152.28" xbr="161.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="458" keyframe="1" outside="0" occluded="0" xtl="-29.57" ytl="152.28" xbr="153.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="459" keyframe="1" outside="0" occluded="0" xtl="-37.24" ytl="152.28" xbr="145.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="460" keyframe="1" outside="0" occluded="0" xtl="-44.91" ytl="152.28" xbr="138.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="461" keyframe="1" outside="0" occluded="0" xtl="-52.57" ytl="152.28" xbr="130.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="462" keyframe="1" outside="0" occluded="0" xtl="-60.24" ytl="152.28" xbr="122.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="463" keyframe="1" outside="0" occluded="0" xtl="-67.91" ytl="152.28" xbr="115.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="464" keyframe="1" outside="0" occluded="0" xtl="-75.57" ytl="152.28" xbr="107.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="465" keyframe="1" outside="0" occluded="0" xtl="-83.24" ytl="152.28" xbr="99.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="466" keyframe="1" outside="0" occluded="0" xtl="-90.91" ytl="152.28" xbr="92.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="467" keyframe="1" outside="0" occluded="0" xtl="-98.57" ytl="152.28" xbr="84.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="468" keyframe="1" outside="0" occluded="0" xtl="-106.24" ytl="152.28" xbr="76.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="469" keyframe="1" outside="0" occluded="0" xtl="-113.91" ytl="152.28" xbr="69.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="470" keyframe="1" outside="0" occluded="0" xtl="-121.57" ytl="152.28" xbr="61.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="471" keyframe="1" outside="0" occluded="0" xtl="-129.24" ytl="152.28" xbr="53.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="472" keyframe="1" outside="0" occluded="0" xtl="-136.91" ytl="152.28" xbr="46.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="473" keyframe="1" outside="0" occluded="0" xtl="-144.57" ytl="152.28" xbr="38.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="474" keyframe="1" outside="0" occluded="0" xtl="-152.24" ytl="152.28" xbr="30.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="475" keyframe="1" outside="0" occluded="0" xtl="-159.91" ytl="152.28" xbr="23.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="476" keyframe="1" outside="0" occluded="0" xtl="-167.57" ytl="152.28" xbr="15.47" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="477" keyframe="1" outside="0" occluded="0" xtl="-175.24" ytl="152.28" xbr="7.80" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="478" keyframe="1" outside="0" occluded="0" xtl="-182.91" ytl="152.28" xbr="0.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="479" keyframe="1" outside="1" occluded="0" xtl="-182.91" ytl="152.28" xbr="0.13" ybr="411.24" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
  </track>
  <track id="9" label="face" source="manual" group_id="5">
    <box frame="378" keyframe="1" outside="0" occluded="0" xtl="633.16" ytl="174.64" xbr="682.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="379" keyframe="1" outside="0" occluded="0" xtl="625.49" ytl="174.64" xbr="674.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="380" keyframe="1" outside="0" occluded="0" xtl="617.83" ytl="174.64" xbr="667.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="381" keyframe="1" outside="0" occluded="0" xtl="610.16" ytl="174.64" xbr="659.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="382" keyframe="1" outside="0" occluded="0" xtl="602.49" ytl="174.64" xbr="651.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="383" keyframe="1" outside="0" occluded="0" xtl="594.83" ytl="174.64" xbr="644.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="384" keyframe="1" outside="0" occluded="0" xtl="587.16" ytl="174.64" xbr="636.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="385" keyframe="1" outside="0" occluded="0" xtl="579.49" ytl="174.64" xbr="628.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="386" keyframe="1" outside="0" occluded="0" xtl="571.83" ytl="174.64" xbr="621.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="387" keyframe="1" outside="0" occluded="0" xtl="564.16" ytl="174.64" xbr="613.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="388" keyframe="1" outside="0" occluded="0" xtl="556.49" ytl="174.64" xbr="605.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="389" keyframe="1" outside="0" occluded="0" xtl="548.83" ytl="174.64" xbr="598.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="390" keyframe="1" outside="0" occluded="0" xtl="541.16" ytl="174.64" xbr="590.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="391" keyframe="1" outside="0" occluded="0" xtl="533.49" ytl="174.64" xbr="582.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="392" keyframe="1" outside="0" occluded="0" xtl="525.83" ytl="174.64" xbr="575.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="393" keyframe="1" outside="0" occluded="0" xtl="518.16" ytl="174.64" xbr="567.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="394" keyframe="1" outside="0" occluded="0" xtl="510.49" ytl="174.64" xbr="559.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="395" keyframe="1" outside="0" occluded="1" xtl="502.83" ytl="174.64" xbr="552.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="396" keyframe="1" outside="0" occluded="1" xtl="495.16" ytl="174.64" xbr="544.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="397" keyframe="1" outside="0" occluded="1" xtl="487.49" ytl="174.64" xbr="536.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="398" keyframe="1" outside="0" occluded="1" xtl="479.83" ytl="174.64" xbr="529.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="399" keyframe="1" outside="0" occluded="1" xtl="472.16" ytl="174.64" xbr="521.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="400" keyframe="1" outside="0" occluded="1" xtl="464.49" ytl="174.64" xbr="513.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="401" keyframe="1" outside="0" occluded="1" xtl="456.83" ytl="174.64" xbr="506.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="402" keyframe="1" outside="0" occluded="1" xtl="449.16" ytl="174.64" xbr="498.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="403" keyframe="1" outside="0" occluded="1" xtl="441.49" ytl="174.64" xbr="490.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="404" keyframe="1" outside="0" occluded="1" xtl="433.83" ytl="174.64" xbr="483.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="405" keyframe="1" outside="0" occluded="1" xtl="426.16" ytl="174.64" xbr="475.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="406" keyframe="1" outside="0" occluded="1" xtl="418.49" ytl="174.64" xbr="467.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="407" keyframe="1" outside="0" occluded="1" xtl="410.83" ytl="174.64" xbr="460.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="408" keyframe="1" outside="0" occluded="1" xtl="403.16" ytl="174.64" xbr="452.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="409" keyframe="1" outside="0" occluded="1" xtl="395.49" ytl="174.64" xbr="444.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="410" keyframe="1" outside="0" occluded="1" xtl="387.83" ytl="174.64" xbr="437.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="411" keyframe="1" outside="0" occluded="1" xtl="380.16" ytl="174.64" xbr="429.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="412" keyframe="1" outside="0" occluded="1" xtl="372.49" ytl="174.64" xbr="421.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="413" keyframe="1" outside="0" occluded="1" xtl="364.83" ytl="174.64" xbr="414.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="414" keyframe="1" outside="0" occluded="1" xtl="357.16" ytl="174.64" xbr="406.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="415" keyframe="1" outside="0" occluded="1" xtl="349.49" ytl="174.64" xbr="398.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="416" keyframe="1" outside="0" occluded="1" xtl="341.83" ytl="174.64" xbr="391.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="417" keyframe="1" outside="0" occluded="1" xtl="334.16" ytl="174.64" xbr="383.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="418" keyframe="1" outside="0" occluded="1" xtl="326.49" ytl="174.64" xbr="375.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="419" keyframe="1" outside="0" occluded="1" xtl="318.83" ytl="174.64" xbr="368.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="420" keyframe="1" outside="0" occluded="1" xtl="311.16" ytl="174.64" xbr="360.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="421" keyframe="1" outside="0" occluded="1" xtl="303.49" ytl="174.64" xbr="352.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="422" keyframe="1" outside="0" occluded="1" xtl="295.83" ytl="174.64" xbr="345.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="423" keyframe="1" outside="0" occluded="1" xtl="288.16" ytl="174.64" xbr="337.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="424" keyframe="1" outside="0" occluded="1" xtl="280.49" ytl="174.64" xbr="329.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="425" keyframe="1" outside="0" occluded="1" xtl="272.83" ytl="174.64" xbr="322.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="426" keyframe="1" outside="0" occluded="1" xtl="265.16" ytl="174.64" xbr="314.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="427" keyframe="1" outside="0" occluded="1" xtl="257.49" ytl="174.64" xbr="306.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="428" keyframe="1" outside="0" occluded="1" xtl="249.83" ytl="174.64" xbr="299.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="429" keyframe="1" outside="0" occluded="1" xtl="242.16" ytl="174.64" xbr="291.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="430" keyframe="1" outside="0" occluded="1" xtl="234.49" ytl="174.64" xbr="283.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="431" keyframe="1" outside="0" occluded="1" xtl="226.83" ytl="174.64" xbr="276.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="432" keyframe="1" outside="0" occluded="1" xtl="219.16" ytl="174.64" xbr="268.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="433" keyframe="1" outside="0" occluded="1" xtl="211.49" ytl="174.64" xbr="260.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="434" keyframe="1" outside="0" occluded="1" xtl="203.83" ytl="174.64" xbr="253.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="435" keyframe="1" outside="0" occluded="1" xtl="196.16" ytl="174.64" xbr="245.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="436" keyframe="1" outside="0" occluded="1" xtl="188.49" ytl="174.64" xbr="237.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="437" keyframe="1" outside="0" occluded="1" xtl="180.83" ytl="174.64" xbr="230.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="438" keyframe="1" outside="0" occluded="1" xtl="173.16" ytl="174.64" xbr="222.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="439" keyframe="1" outside="0" occluded="1" xtl="165.49" ytl="174.64" xbr="214.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="440" keyframe="1" outside="0" occluded="1" xtl="157.83" ytl="174.64" xbr="207.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="441" keyframe="1" outside="0" occluded="1" xtl="150.16" ytl="174.64" xbr="199.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="442" keyframe="1" outside="0" occluded="1" xtl="142.49" ytl="174.64" xbr="191.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="443" keyframe="1" outside="0" occluded="1" xtl="134.83" ytl="174.64" xbr="184.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="444" keyframe="1" outside="0" occluded="1" xtl="127.16" ytl="174.64" xbr="176.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="445" keyframe="1" outside="0" occluded="1" xtl="119.49" ytl="174.64" xbr="168.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="446" keyframe="1" outside="0" occluded="1" xtl="111.83" ytl="174.64" xbr="161.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="447" keyframe="1" outside="0" occluded="1" xtl="104.16" ytl="174.64" xbr="153.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="448" keyframe="1" outside="0" occluded="1" xtl="96.49" ytl="174.64" xbr="145.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="449" keyframe="1" outside="0" occluded="1" xtl="88.83" ytl="174.64" xbr="138.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="450" keyframe="1" outside="0" occluded="1" xtl="81.16" ytl="174.64" xbr="130.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="451" keyframe="1" outside="0" occluded="1" xtl="73.49" ytl="174.64" xbr="122.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="452" keyframe="1" outside="0" occluded="1" xtl="65.83" ytl="174.64" xbr="115.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="453" keyframe="1" outside="0" occluded="1" xtl="58.16" ytl="174.64" xbr="107.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="454" keyframe="1" outside="0" occluded="1" xtl="50.49" ytl="174.64" xbr="99.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="455" keyframe="1" outside="0" occluded="1" xtl="42.83" ytl="174.64" xbr="92.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="456" keyframe="1" outside="0" occluded="1" xtl="35.16" ytl="174.64" xbr="84.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="457" keyframe="1" outside="0" occluded="0" xtl="27.49" ytl="174.64" xbr="76.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="458" keyframe="1" outside="0" occluded="0" xtl="19.83" ytl="174.64" xbr="69.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="459" keyframe="1" outside="0" occluded="0" xtl="12.16" ytl="174.64" xbr="61.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="460" keyframe="1" outside="0" occluded="0" xtl="4.49" ytl="174.64" xbr="53.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="461" keyframe="1" outside="0" occluded="0" xtl="-3.17" ytl="174.64" xbr="46.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="462" keyframe="1" outside="0" occluded="0" xtl="-10.84" ytl="174.64" xbr="38.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="463" keyframe="1" outside="0" occluded="0" xtl="-18.51" ytl="174.64" xbr="30.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="464" keyframe="1" outside="0" occluded="0" xtl="-26.17" ytl="174.64" xbr="23.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="465" keyframe="1" outside="0" occluded="0" xtl="-33.84" ytl="174.64" xbr="15.56" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="466" keyframe="1" outside="0" occluded="0" xtl="-41.51" ytl="174.64" xbr="7.89" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="467" keyframe="1" outside="0" occluded="0" xtl="-49.17" ytl="174.64" xbr="0.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
    <box frame="468" keyframe="1" outside="1" occluded="0" xtl="-49.17" ytl="174.64" xbr="0.23" ybr="237.04" z_order="0">
      <attribute name="person_id">5</attribute>
    </box>
  </track>
</annotations>

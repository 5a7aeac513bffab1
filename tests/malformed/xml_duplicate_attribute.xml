<?xml version="1.0" encoding="utf-8"?>
<annotations>
<version>1.1</version>
<meta><task><mode>annotation</mode><size>10</size><start_frame>0</start_frame><stop_frame>9</stop_frame><frame_filter></frame_filter><labels><label><name>body</name></label><label><name>face</name></label></labels><original_size><width>640</width><height>480</height></original_size></task></meta>
<image id="0" name="a" width="640" height="480"><box label="body" xtl="1" ytl="1" xbr="9" ybr="9"><attribute name="person_id">3</attribute></box><box label="body" xtl="2" xtl="3" ytl="1" xbr="9" ybr="9"><attribute name="person_id">3</attribute></box></image></annotations>

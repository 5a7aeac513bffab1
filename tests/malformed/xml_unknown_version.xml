<?xml version="1.0" encoding="utf-8"?>
<annotations>
<version>2.0</version>
<meta><task><size>10</size><start_frame>0</start_frame><stop_frame>9</stop_frame><frame_filter></frame_filter><labels><label><name>body</name></label><label><name>face</name></label></labels><original_size><width>640</width><height>480</height></original_size></task></meta>
<track id="0" label="body">
<box frame="0" keyframe="1" outside="0" occluded="0" xtl="10" ytl="10" xbr="50" ybr="90"></box></track></annotations>

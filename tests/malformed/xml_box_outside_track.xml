<?xml version="1.0" encoding="utf-8"?>
<annotations>
<version>1.1</version>
<meta><task><size>10</size><labels><label><name>body</name></label></labels><original_size><width>640</width><height>480</height></original_size></task></meta>
<box frame="0" keyframe="1" xtl="1" ytl="1" xbr="9" ybr="9"></box>
</annotations>

<?xml version="1.0" encoding="utf-8"?>
<annotations>
<version>1.1</version>
<meta><task><size>10</size><labels><label><name>body</name></label></labels><original_size><width>640</width><height>480</height></original_size></task></meta>
<track id="0" label="body">
<image id="0" name="a"><box label="body" xtl="1" ytl="1" xbr="9" ybr="9"></box></image></track>
</annotations>

<?xml version="1.0" encoding="utf-8"?>
<rhubarbResult>
  <metadata>
    <soundFile>/home/anim/grid/bbaf2n.wav</soundFile>
    <duration>2.97</duration>
  </metadata>
  <mouthCues>
    <mouthCue start="0.00" end="0.48">X</mouthCue>
    <mouthCue start="0.48" end="0.54">B</mouthCue>
    <mouthCue start="0.54" end="0.57">C</mouthCue>
    <mouthCue start="0.57" end="0.81">B</mouthCue>
    <mouthCue start="0.81" end="0.87">X</mouthCue>
    <mouthCue start="0.87" end="0.99">A</mouthCue>
    <mouthCue start="0.99" end="1.13">B</mouthCue>
    <mouthCue start="1.13" end="1.18">A</mouthCue>
    <mouthCue start="1.18" end="1.29">B</mouthCue>
    <mouthCue start="1.29" end="1.37">F</mouthCue>
    <mouthCue start="1.37" end="1.41">B</mouthCue>
    <mouthCue start="1.41" end="1.51">C</mouthCue>
    <mouthCue start="1.51" end="1.56">G</mouthCue>
    <mouthCue start="1.56" end="1.60">B</mouthCue>
    <mouthCue start="1.60" end="1.75">G</mouthCue>
    <mouthCue start="1.75" end="1.93">F</mouthCue>
    <mouthCue start="1.93" end="2.09">C</mouthCue>
    <mouthCue start="2.09" end="2.97">X</mouthCue>
  </mouthCues>
</rhubarbResult>

<?xml version="1.0" encoding="utf-8"?>
<rhubarbResult>
  <metadata>
    <soundFile>C:\Documents\hello-there.wav</soundFile>
    <duration>0.77</duration>
  </metadata>
  <mouthCues>
    <mouthCue start="0.00" end="0.14">X</mouthCue>
    <mouthCue start="0.14" end="0.19">C</mouthCue>
    <mouthCue start="0.19" end="0.38">E</mouthCue>
    <mouthCue start="0.38" end="0.45">F</mouthCue>
    <mouthCue start="0.45" end="0.52">B</mouthCue>
    <mouthCue start="0.52" end="0.59">C</mouthCue>
    <mouthCue start="0.59" end="0.73">B</mouthCue>
    <mouthCue start="0.73" end="0.77">X</mouthCue>
  </mouthCues>
</rhubarbResult>

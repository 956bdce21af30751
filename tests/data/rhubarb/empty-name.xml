<?xml version="1.0" encoding="utf-8"?>
<rhubarbResult>
  <metadata>
    <soundFile/>
    <duration>0.00</duration>
  </metadata>
  <mouthCues>
    <mouthCue start="0.00" end="0.00">X</mouthCue>
  </mouthCues>
</rhubarbResult>

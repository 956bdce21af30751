<?xml version="1.0" encoding="utf-8"?>
<rhubarbResult>
  <metadata>
    <soundFile>&#32;  </soundFile>
    <duration>0.00</duration>
  </metadata>
  <mouthCues>
    <mouthCue start="0.00" end="0.00">A</mouthCue>
  </mouthCues>
</rhubarbResult>

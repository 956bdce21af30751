<?xml version="1.0" encoding="utf-8"?>
<rhubarbResult>
  <metadata>
    <soundFile>/tmp/R&amp;D &lt;&quot;Tom&apos;s&quot;&gt;/a.wav</soundFile>
    <duration>0.50</duration>
  </metadata>
  <mouthCues>
    <mouthCue start="0.00" end="0.50">A</mouthCue>
  </mouthCues>
</rhubarbResult>

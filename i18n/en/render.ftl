# Names and summaries of the shared pipeline's pieces (src/): sample patterns, render, diff and
# trace summaries, errors' details.
pattern-centre = 1 sample, the centre
pattern-grid = { $n }×{ $n } grid
pattern-rotated = 4× rotated grid

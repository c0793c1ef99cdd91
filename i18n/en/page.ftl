# The frame of the HTML pages (src/report/page.rs, src/report/contents.rs). The lessons' own
# texts come later (see i18n/README.md).
page-lesson-title = Lesson { $number }: { $title }
page-all-lessons = ← All lessons
page-look = What to look at
page-overview = The stage in pictures
page-steps = The stage, step by step
page-formulas = Formulas and pictures
page-yourself = Write it yourself
page-yourself-where = In <code>{ $file }</code>; <code>tutor check { $id } --mine</code> checks it, <code>tutor run { $id } --mine</code> draws it.
page-numbers = Key numbers
page-blocks = Matrices and tables
page-more = More pictures
page-toc = On this page
page-toc-figures = The figures, where each one is
page-toc-after = after ({ $tag })
page-toc-top = at the top
page-toc-more = under More pictures
page-figure = Figure { $number }.
page-shows = shows
page-look-label = Look:
# The prefix of a "what to look at" item about one figure, which the page shows beside it.
page-look-figure = Figure { $number }:
page-as-text = as text
page-pixels = { $width } × { $height } pixels
contents-title = tutor: the rasterization pipeline, lesson by lesson
contents-heading = The rasterization pipeline, lesson by lesson
contents-summary = The course has { $count } lessons, one stage of the software rasterizer each (GAMES101 Assignment 3, tinyrenderer), all on the one shared rasterizer. Each page puts the stage's formulas beside the pictures that show them, with the numbers of this run. <code>tutor run all --out DIR</code> writes these pages; <code>tutor run all --mine</code> adds your own version of each lesson beside the reference's.
contents-lesson = Lesson { $number }. { $title }
contents-your-version = (your version)
contents-mine = Your version, drawn with your functions from <code>learner/</code>: <a href="{ $page }">{ $page }</a>
contents-not-written = Not written here yet: <code>tutor run { $id } --out { $dir }</code>
# The terminal's frame of `tutor explain` and `tutor run` (src/report/mod.rs).
explain-formulas = Formulas
explain-steps = Steps
explain-yourself = Write it yourself: { $file } (`tutor check { $id } --mine` checks it)
run-key-numbers = Key numbers
run-pictures = Pictures
run-wrote = Wrote

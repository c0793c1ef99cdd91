# What `tutor check --mine` and `tutor hint` say of the learner's functions (src/learn_cmd.rs).
learn-progress-not-recorded = note: could not record progress in { $path } ({ $why })
learn-progress-not-recorded-advice = note: could not record progress in { $path } ({ $why }); set TUTOR_STATE to a file that can be written, or `tutor list` will not show this check
learn-your-functions = your functions in { $file }
learn-not-compiling = DOES NOT COMPILE
learn-not-compiling-total = 0/{ $total } checked — fix { $file } first (the compiler's messages are above); the other lessons are not affected
learn-passed = { $passed }/{ $total } passed
learn-all-pass = — every check passes. Well done.
learn-not-written = — not written yet: open { $file } (`tutor hint { $id }` says how to start)
learn-first-failure = — `tutor hint { $id }` explains the first failure
hint-tasks = The functions to write:
hint-all-pass = All { $total } checks pass with your functions. `tutor run { $id } --mine` draws the lesson's picture with them beside the reference's.
hint-start = How to start: { $text }
hint-stopped = { $check } stopped: { $why }
hint-stuck = A function that does not return is stuck in a loop: a `while` whose condition never changes, a `loop` without a `break`, a counter that runs the wrong way. What the check does: { $about }
hint-panic = A panic is a bug in your function: an index out of range, an unwrap of None, a division of integers by zero. The line above says where. What the check does: { $about }
hint-fails = { $check } fails: { $about }
hint-hint = Hint: { $text }
hint-total = { $passed }/{ $total } checks pass.
# What stopped the learner's code (src/practice.rs) and what is being built (src/delegate.rs).
caught-function-line = { $function }, line { $line }
caught-line = line { $line }
caught-not-written = not written yet: open { $file } ({ $function })
caught-panicked = your code panicked at { $location }: { $message }
caught-not-run = not run: { $because }
caught-timed-out = your `{ $function }` did not return within { $seconds } (an endless loop?); --time-limit SECS changes the limit
caught-check-timed-out = the check with your code did not finish within { $seconds }; --time-limit SECS changes the limit
building-your-code = building your code ({ $what }) …
building-every-lesson = every lesson in { $folder }
# What to look at in `tutor run LESSON --mine` (src/learn_cmd.rs).
mine-look-1 = The picture: yours on the left, the reference in the middle, their difference on the right — black where they agree to the last bit, pale yellow where a channel is 32/255 or more off.
mine-look-2 = Where the difference lights up says which inputs your function gets wrong: everywhere (a formula), at the edges (a rule for ties or clamping), in one half (a sign, a flip).
mine-look-3 = The checks below give the input, the expected and your value for each failure, and a hint that names the likely mistake; `tutor hint` repeats the first one.
# The report of the learner's checks and the picture of their functions (src/practice.rs,
# src/learn_cmd.rs).
practice-hint-endless = a loop whose condition never changes, or one that counts the wrong way, is the usual cause
practice-hint-panic = a panic is a bug in your function; the line above says where
practice-did-not-return = your code did not return in { $check }
practice-figure-title = Your functions against the reference
practice-figure-caption = { $what } Left: drawn with your functions from { $file }; middle: the same with the reference functions; right: the largest channel difference per pixel (black = equal, pale yellow = 32/255 or more).
practice-panel-yours = yours ({ $file })
practice-panel-reference = reference
practice-panel-difference = difference
practice-bar = |Δ| /255
practice-number-psnr = PSNR yours vs reference
practice-number-within = pixels within 8/255
practice-number-differ = pixels that differ at all
practice-number-file = your file
practice-number-passed = checks passed
practice-number-state = state
practice-number-picture = picture
practice-block-checks = Checks of your functions
# Building and running the learner's programs (src/runner.rs).
runner-no-tutor-folder = your own code is built from the tutor's folder, and { $folder } is not there any more; run `cargo run -- ...` from a clone of the tutor
runner-cargo-unfinished = cargo did not finish
runner-build-failed = cargo build failed
runner-not-built = the program with your lessons ({ $lessons }) was not built: { $why }
runner-signal-6 = it aborted (signal 6): most often a stack overflow — a function that calls itself without end
runner-signal-11 = it crashed (signal 11, a segmentation fault)
runner-signal-9 = it was killed (signal 9): out of memory?
runner-signal = it was stopped by signal { $signal }
runner-no-status = it stopped without an exit status
# tutor watch (src/watch.rs) and the learner's programs ending badly (src/delegate.rs).
watch-command-empty = { $var } is set but empty; unset it, or give a command such as `cargo test`
watch-no-exe = cannot find this tutor's own program: { $cause }
watch-fix-var = check { $var }
watch-fix-path = check that cargo is on your PATH
watch-cannot-start = cannot start `{ $command }`: { $cause }; { $fix }
watch-passed = ── { $lesson }: the check passed ──
watch-exit-status = exit status { $code }
watch-by-signal = stopped by a signal
watch-failed = ── { $lesson }: the check failed ({ $how }); fix your code and save again ──
watch-not-a-folder = cannot watch { $dir }: it is not a folder; put your versions of the lesson's functions in that folder, or point { $var } at yours
watch-no-folder = cannot watch { $dir }: it does not exist; put your versions of the lesson's functions in that folder, or point { $var } at yours
watch-cannot-watch = cannot start watching { $dir }: { $cause }
watch-stopped = the watch of { $dir } stopped
watch-error = ── the watch reported an error: { $cause }; still watching ──
watch-start = ── { $lesson } ({ $title }): { $command } ──
watch-watching = ── watching { $dir } for changes (Ctrl-C to stop) ──
watch-changed = ── { $changed } changed: checking { $lesson } ──
delegate-lesson-check = { $lesson }'s check
delegate-render = the render with your code
delegate-crashed = { $what } did not finish: { $why } — your code is the likely cause; the tutor goes on
delegate-stopped = { $what } was stopped: it ran far past the time limit of { $limit }
watch-cannot-watch-dir = cannot watch { $dir }: { $cause }

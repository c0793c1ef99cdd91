# The language itself: its tag for <html lang> and its name.
lang-tag = en
lang-name = English

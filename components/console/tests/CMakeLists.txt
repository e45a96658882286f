# tests: below

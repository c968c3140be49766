# The fuzzers' regression cases (docs/reliability.md): every input that ever crashed,
# hung or exhausted memory in a fuzz target (tests/fuzz_regressions/<target>/) and
# hand-made absurd-size headers, replayed with the ordinary compiler through the same
# entry points (fuzz/entries).
waterline_test(test_fuzz_regressions SOURCES test_fuzz_regressions.cpp LIBS wl_fuzz_entries
               LABELS io fuzz TIMEOUT 120)

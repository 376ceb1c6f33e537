# The keyword decks (keyword/): export -> import round trips, the fixed-format syntax of the
# written deck, bad decks. The CLI's export-keyword / import-keyword are in tests/cli.
si_module_tests(keyword LIBS si::keyword)

# End-to-end tests: deckbench on real and synthesized data, and the installed package.

// bayesian: below

"""The claim language: syntax whitelist, exact parsing, definedness, the Claim record, resolved claims, loading files, size budgets."""

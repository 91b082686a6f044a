"""Running claims: the engine (methods and lemmas of one claim), verdicts, result records, options, and worker processes with time limits."""

"""Reports of a run: JSON, tables, the Markdown ledger (``report``), JUnit XML (``junit``)."""

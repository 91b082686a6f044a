# pre-commit hook of certify: check claims files with `certify verify` (README, "certify verify in CI").
# In your .pre-commit-config.yaml, set `files:` to match your claims files (TOML; a .py claims file is code
# and runs with your rights).
- id: certify-verify
  name: certify verify
  description: Check claims files mechanically; fails when a verdict differs from the claim's `expected`.
  entry: certify verify --quiet
  language: python
  files: '(^|/)[^/]*claims[^/]*\.toml$'
  pass_filenames: true
  require_serial: true

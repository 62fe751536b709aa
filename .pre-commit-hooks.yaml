# pre-commit hooks that kdsl provides to model repositories (https://pre-commit.com).
# Use it from a repository's .pre-commit-config.yaml with the model folder as argument;
# docs/ci.md shows how, for one work cell or several.
- id: kdsl-check
  name: kdsl check
  description: >-
    Check a kdsl work-cell model: semantic rules, agreement of the generated artifacts, and that
    the committed generated/ folder is in sync with the model (run 'kdsl build' to fix it).
  entry: kdsl check
  language: python
  pass_filenames: false
  # the model's files; and the generated output (a generated/ folder at the root too), so
  # that a hand edit of it is caught
  files: (\.kdsl|\.ya?ml|(^|/)generated/.*)$
  require_serial: true

#!/bin/sh
# docs/options.md is `voxface options --markdown`: the page is generated from the option tables
# the CLI's flags are made from, so an option added, renamed or re-defaulted without regenerating
# the page (make docs-options) fails here. Usage: options_page_test.sh VOXFACE DOCS_OPTIONS_MD
set -eu
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
"$1" options --markdown >"$tmp"
if ! diff -u "$2" "$tmp"; then
  echo "options_page_test: $2 differs from 'voxface options --markdown' (run: make docs-options)" >&2
  exit 1
fi

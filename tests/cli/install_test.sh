#!/usr/bin/env bash
# `cmake --install` into a temporary prefix, then the installed binary, man page, bash
# completion and scenes used from there (ctest: Install.PrefixHoldsAWorkingGyrophase).
#   install_test.sh CMAKE BUILD_DIR
set -euo pipefail
cmake=$1
build=$2
prefix=$(mktemp -d /tmp/gyrophase_install.XXXXXX)
trap 'rm -rf "$prefix"' EXIT
"$cmake" --install "$build" --prefix "$prefix" >/dev/null
g=$prefix/bin/gyrophase
[[ $("$g" --version) == "gyrophase "* ]]
# The installed scenes run from the prefix, outside the source tree.
cd "$prefix"
json=$("$g" spinup share/gyrophase/scenes/static_regulator.toml --json -)
[[ $json == *'"stationary_speeds"'* ]]
"$g" portrait share/gyrophase/scenes/default.toml -o "$prefix/p.png" --dpi 50 >/dev/null
head -c 8 "$prefix/p.png" | od -An -c | grep -q 'P   N   G'
# gyrophase(1): roff with every command.
man=$prefix/share/man/man1/gyrophase.1
head -1 "$man" | grep -q '^\.TH GYROPHASE 1'
for c in spinup portrait orbit drift animate simulate validate sweep sweep-merge hash check; do
  grep -qFx ".SS ${c//-/\\-}" "$man" || { echo "the man page lacks $c"; exit 1; }
done
if command -v groff >/dev/null; then groff -man -Tutf8 -ww "$man" >/dev/null; fi
# The bash completion: it loads, completes the commands and a command's options.
completion=$prefix/share/bash-completion/completions/gyrophase
bash -c "source '$completion'
COMP_WORDS=(gyrophase sw); COMP_CWORD=1; _gyrophase; [[ \" \${COMPREPLY[*]} \" == *' sweep '* ]]
COMP_WORDS=(gyrophase sweep --va); COMP_CWORD=2; _gyrophase; [[ \${COMPREPLY[*]} == --vary ]]"
# The Python module, where it was built: it imports from the prefix and computes.
module=$(find "$prefix" -name 'gyrophase*.so' -path '*dist-packages*' | head -1)
if [ -n "$module" ]; then
  PYTHONPATH=$(dirname "$module") /usr/bin/python3 -c \
    "import gyrophase; assert gyrophase.spinup(gyrophase.Scene.default())['speeds']"
fi
# gyrophase help COMMAND is COMMAND --help.
[ "$("$g" help drift)" = "$("$g" drift --help)" ]
echo "installed into $prefix: binary, gyrophase(1), completion, scenes${module:+ and the Python module} work"

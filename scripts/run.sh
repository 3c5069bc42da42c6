#!/usr/bin/env bash
# Set up a fresh machine and run tmo: `bash scripts/run.sh main` (the main job) or
# `bash scripts/run.sh test` (the whole test suite). Installs what it needs: Debian packages
# with apt-get, Python packages into .venv beside this repository.
set -euo pipefail
cd "$(dirname "$0")/.."

what="${1:-main}"
venv=.venv

apt_packages=(swi-prolog-nox chromium espeak-ng)  # SWI-Prolog for the Prolog backend; Chromium for the console's browser tests; espeak-ng for speech

install_apt() {
    local missing=()
    for pkg in "${apt_packages[@]}"; do
        dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
    done
    if [ ${#missing[@]} -gt 0 ]; then
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
    fi
}

install_python() {
    local extras="$1"
    [ -x "$venv/bin/python" ] || python3 -m venv "$venv"
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check --upgrade pip
    # torch first, the CPU build, so that nothing that depends on it pulls a CUDA build
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check "torch==2.13.0"
    "$venv/bin/python" -m pip install --quiet --disable-pip-version-check -e ".$extras"
}

case "$what" in
    main)
        install_python ""
        "$venv/bin/tmo" reproduce --quick --out runs/quick
        ;;
    test)
        [ ${#apt_packages[@]} -eq 0 ] || install_apt
        install_python "[test,ray,voice,speech-samples]"
        "$venv/bin/ruff" check .
        "$venv/bin/ruff" format --check .
        "$venv/bin/python" -m pytest tests
        ;;
    *)
        echo "usage: bash scripts/run.sh main|test" >&2
        exit 2
        ;;
esac

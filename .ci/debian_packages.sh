# Sourced by every script that installs Debian packages: the one way they do it.

# install_missing PACKAGE...: installs those not installed yet with apt-get
# (--no-install-recommends: with recommends, the cross compilers together do not resolve),
# as root or through sudo; the package lists are updated once per process tree.
install_missing() {
    local missing=() package sudo_if_needed=""
    for package in "$@"; do
        dpkg-query -W -f='${Status}' "$package" 2> /dev/null | grep -q "install ok installed" || missing+=("$package")
    done
    [ ${#missing[@]} -gt 0 ] || return 0
    echo "installing ${missing[*]}"
    if [ "$(id -u)" -ne 0 ]; then sudo_if_needed="sudo"; fi
    if [ -z "${SUNSAFEPOINT_APT_UPDATED:-}" ]; then
        $sudo_if_needed env DEBIAN_FRONTEND=noninteractive apt-get update -qq
        export SUNSAFEPOINT_APT_UPDATED=1
    fi
    $sudo_if_needed env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null
}

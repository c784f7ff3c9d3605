#!/bin/sh
# Run `quadevo ARGS` under mpirun as if on two machines: rank 0 in this
# network namespace, ranks 1 and 2 in a new one behind a veth pair, so that
# every message (MPI's and mpirun's own) crosses TCP between two network
# stacks. mpirun reaches the "remote node" through an rsh agent that enters
# the namespace instead of ssh. Needs root (CAP_NET_ADMIN) and iproute2.
# usage: mpi_netns.sh MPIRUN QUADEVO ARGS...
set -eu
mpirun="$1"; shift
binary="$1"; shift
tag="q$$"
net=$(( $$ % 200 + 20 ))
work=$(mktemp -d)
cleanup() {
  ip link del "${tag}a" 2>/dev/null || true
  ip netns del "$tag" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT INT TERM
ip netns add "$tag"
ip link add "${tag}a" type veth peer name "${tag}b"
ip link set "${tag}b" netns "$tag"
ip addr add "10.79.$net.1/24" dev "${tag}a"
ip link set "${tag}a" up
ip netns exec "$tag" ip addr add "10.79.$net.2/24" dev "${tag}b"
ip netns exec "$tag" ip link set "${tag}b" up
ip netns exec "$tag" ip link set lo up
cat > "$work/rsh" <<AGENT
#!/bin/sh
shift  # the host: always the namespace
exec ip netns exec $tag sh -c "\$*"
AGENT
chmod +x "$work/rsh"
printf 'localhost slots=1\n10.79.%s.2 slots=2\n' "$net" > "$work/hosts"
OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "$mpirun" -np 3 --hostfile "$work/hosts" \
  --mca plm_rsh_agent "$work/rsh" --mca btl tcp,self \
  --mca btl_tcp_if_include "10.79.$net.0/24" --mca oob_tcp_if_include "10.79.$net.0/24" \
  "$binary" "$@"

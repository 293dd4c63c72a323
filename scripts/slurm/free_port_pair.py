#!/usr/bin/python3
"""Prints the first port p of [START, START + 1000), in steps of 2, such that p and p + 1 are both
free here (for slurmctld and slurmd of a local cluster; another cluster may use SLURM's default
6817). Usage: free_port_pair.py START"""
import socket
import sys


def free(port):
    try:
        s = socket.socket()
        s.bind(("", port))
        s.close()
        return True
    except OSError:
        return False


def main():
    start = int(sys.argv[1])
    for port in range(start, start + 1000, 2):
        if free(port) and free(port + 1):
            print(port)
            return 0
    print("free_port_pair.py: no two free ports in [%d, %d)" % (start, start + 1000), file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())

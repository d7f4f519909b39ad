"""`deck.sweep` on a two-node ray.cluster_utils.Cluster (one CPU per node), joined by its
address as a user joins a real cluster: both nodes run, and the table equals the local
processes' row for row."""

from __future__ import annotations

import pytest

from conftest import require_module, scored_rows, small_spec
from deck import scale, sweep


@pytest.fixture(scope="module")
def cluster():
    require_module("ray")
    from ray.cluster_utils import Cluster

    c = Cluster(initialize_head=True, head_node_args={"num_cpus": 1, "include_dashboard": False})
    c.add_node(num_cpus=1)
    c.wait_for_nodes()
    yield c
    c.shutdown()


def test_two_node_cluster_sweep_equals_local_processes(cluster, small_sweep_reference, tmp_path):
    import ray

    _, ref_rows = small_sweep_reference
    assert not ray.is_initialized()
    res = sweep.run_sweep(small_spec(), tmp_path, scale.Backend.ray(cluster.address),
                          progress=False, plots=False)
    assert not ray.is_initialized()  # the session it joined is closed again
    assert scored_rows(res.rows) == ref_rows
    assert res.workers == 2 and res.ray_init_s > 0
    assert len(res.nodes) == 2 and sum(res.nodes.values()) == 8, res.nodes

"""The one atomic writer: unique temporaries, nothing left behind."""

import threading

import pytest

from drake_curio.atomic import write_atomic


def test_two_writers_of_one_path_never_tear_it_and_leave_no_temporary(tmp_path):
    """Many threads write one path at once (two `report --out R` would): every
    read sees one whole version, and no temporary remains."""
    target = tmp_path / "report.html"
    versions = [(f"version {k} " * 20000).encode() for k in range(8)]
    errors = []

    def write(data):
        try:
            for _ in range(10):
                write_atomic(target, data)
        except Exception as error:  # noqa: BLE001 -- recorded and asserted below
            errors.append(error)

    threads = [threading.Thread(target=write, args=(v,)) for v in versions]
    for thread in threads:
        thread.start()
    seen = set()
    while any(t.is_alive() for t in threads):
        if target.exists():
            seen.add(target.read_bytes())
    for thread in threads:
        thread.join()
    assert errors == [] and seen <= set(versions) and target.read_bytes() in versions
    assert [p.name for p in tmp_path.iterdir()] == ["report.html"]


def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path, monkeypatch):
    target = tmp_path / "evaluation.csv"
    write_atomic(target, "old\n")

    def full_disk(fd):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr("os.fsync", full_disk)
    with pytest.raises(OSError, match="No space left"):
        write_atomic(target, "new\n")
    assert target.read_text() == "old\n" and [p.name for p in tmp_path.iterdir()] == ["evaluation.csv"]
    assert (target.stat().st_mode & 0o777) == 0o644

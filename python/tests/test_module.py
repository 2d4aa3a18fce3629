"""The module's surface: every function, class, method and property documented."""
import dta


def test_everything_has_a_docstring():
    assert dta.__doc__
    for name in dir(dta):
        if name.startswith("_") or name in ("CAPABILITIES",):
            continue
        obj = getattr(dta, name)
        assert obj.__doc__ and obj.__doc__.strip(), name
        if isinstance(obj, type):
            for member, value in vars(obj).items():
                if member.startswith("_") and member not in ("__init__", "__repr__", "__eq__"):
                    continue
                # a slot's docstring is its value in a __slots__ dict (what help() shows)
                slots = vars(obj).get("__slots__")
                slot_doc = slots.get(member) if isinstance(slots, dict) else None
                assert getattr(value, "__doc__", None) or slot_doc, f"{name}.{member}"


def test_run_columns_are_the_schema():
    cols = dta.run_columns()
    assert cols[:5] == ["scenario", "allocator", "run_seed", "tasks", "robots"]
    assert "reactivity" in cols and "pct_complete" in cols and cols[-1].startswith("msg_")
    assert dta.CAPABILITIES[0] == "ELECTRO_OPTICAL" and len(dta.CAPABILITIES) == 7

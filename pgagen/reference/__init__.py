"""The independent numeric reference evaluator (numpy; shares no product code)."""

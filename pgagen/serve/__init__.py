"""``pgagen serve``: the HTTP API and the playground (docs/design.md §9).

Needs the ``serve`` extra (``pip install -e '.[serve]'``: fastapi, uvicorn, pygments); the
command line imports this package only for ``pgagen serve``.
"""

from __future__ import annotations

import sys


def main_serve(args) -> int:
    """Run the app on uvicorn with the options of ``pgagen serve``."""
    try:
        import uvicorn

        from pgagen.serve.app import ServeConfig, create_app
        from pgagen.serve.deadline import read_deadline_protocol
        from pgagen.serve.guard import served_hosts
    except ImportError as err:
        raise RuntimeError(f"pgagen serve needs the serve extra ({err.name} is missing): "
                           "pip install 'pgagen[serve]'") from None
    if args.workers < 1 or args.timeout <= 0 or args.queue < 0:
        raise ValueError("--workers and --timeout must be positive, --queue at least 0")
    if args.max_connections < 0:
        raise ValueError("--max-connections must be at least 0 (0: no limit)")
    cfg = ServeConfig(workers=args.workers, max_workers=args.max_workers, timeout=args.timeout,
                      memory_mb=args.memory_mb or None, max_terms=args.max_terms or None,
                      max_queue=args.queue,
                      max_body_kb=args.max_body_kb, cache_mb=args.cache_mb,
                      cache_dir=args.cache_dir, cache_disk_mb=args.cache_disk_mb,
                      allow_hosts=served_hosts(args.host, args.allow_host),
                      read_timeout=args.read_timeout, keep_alive=args.keep_alive,
                      max_connections=args.max_connections or None,
                      redis_url=args.redis, redis_ttl_s=args.redis_ttl)
    app = create_app(cfg)
    print(f"pgagen serve: http://{args.host}:{args.port}/ ({cfg.workers} workers, "
          f"{cfg.timeout:g} s budget)", file=sys.stderr, flush=True)
    uvicorn.run(app, host=args.host, port=args.port, log_level=args.log_level,
                access_log=args.log_level in ("info", "debug"),
                http=read_deadline_protocol(cfg.read_timeout),
                timeout_keep_alive=cfg.keep_alive, limit_concurrency=cfg.max_connections)
    return 0

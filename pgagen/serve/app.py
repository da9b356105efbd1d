"""Serve stage, the ASGI app (FastAPI): the /v1 API, the playground page and its assets (docs/design.md §9).

Requests are validated here, looked up in the cache, and otherwise run by the worker pool;
identical requests in flight share one job.  The app process itself never derives anything.
"""

from __future__ import annotations

import asyncio
import json
import threading
from contextlib import asynccontextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from fastapi import FastAPI, Query, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import HTMLResponse, JSONResponse, Response
from fastapi.staticfiles import StaticFiles
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator
from pydantic_core import PydanticCustomError
from starlette.exceptions import HTTPException as StarletteHTTPException

from pgagen import __version__
from pgagen.budget import DEFAULT_MAX_TERMS, check_dim
from pgagen.conventions.report import parse_dims
from pgagen.frontend.spec import check_text
from pgagen.core.profiles import DEFAULT_PROFILE, PROFILES
from pgagen.requests import one_line
from pgagen.core.targets import DEFAULT_LANGUAGES, LANGUAGES
from pgagen.serve.cache import Cache, cache_key, engine_id
from pgagen.serve.guard import JSON_BODY, LOOPBACK_HOSTS, Guard
from pgagen.serve.jobs import Reply, error_reply, json_reply
from pgagen.serve.pool import QueueFull, WorkerPool

STATIC = Path(__file__).resolve().parent / "static"
MAX_EXPR = 4000
#: lists and tables in a request body (a spec's tables nest three deep)
MAX_NESTING = 16
#: queued behind interactive requests (counts, derives, emits, tables)
SLOW_OPS = {"build", "conventions"}


@dataclass
class ServeConfig:
    """The options of `pgagen serve` (see its --help)."""
    workers: int = 2
    max_workers: int | None = None   # with spares for long jobs (default workers + 1)
    timeout: float = 20.0            # seconds of work per request
    memory_mb: int | None = 2048     # RLIMIT_AS of each worker
    max_terms: int | None = DEFAULT_MAX_TERMS   # the CLI's expression-size budget
    max_queue: int = 64              # waiting jobs before 503
    max_body_kb: int = 256           # request body limit (413 beyond)
    cache_mb: int = 64
    cache_dir: str | None = None
    cache_disk_mb: int = 512
    redis_url: str | None = None     # a Redis shared by replicas (redis://host:port/db)
    redis_ttl_s: int | None = None   # expiry of its entries (None: its own maxmemory policy)
    warm: bool = True
    allow_hosts: tuple[str, ...] = LOOPBACK_HOSTS   # Host names served (421 otherwise)
    read_timeout: float = 10.0       # seconds to receive a whole request (then 408, closed)
    keep_alive: float = 5.0          # seconds an idle connection stays open
    max_connections: int | None = 1000   # open connections before 503


def emitter_langs() -> tuple[str, ...]:
    """The languages the emitter offers (:data:`pgagen.core.targets.LANGUAGES`)."""
    return LANGUAGES


# -- request models (field names mirror the CLI flags) ---------------------------------------

def nesting(data: Any) -> int:
    """How deep lists and tables nest in a JSON value (counted without recursion)."""
    deepest, todo = 0, [(data, 0)]
    while todo:
        x, depth = todo.pop()
        deepest = max(deepest, depth)
        if isinstance(x, dict):
            todo.extend((v, depth + 1) for v in x.values())
        elif isinstance(x, list):
            todo.extend((v, depth + 1) for v in x)
    return deepest


class ApiRequest(BaseModel):
    """A request body: no unknown keys, no coercion (``true`` is not a number, ``1`` not a
    flag), at most :data:`MAX_NESTING` levels deep, and every string Unicode text (no lone
    surrogate); checked before anything else."""
    model_config = ConfigDict(extra="forbid", strict=True)

    @model_validator(mode="before")
    @classmethod
    def _shape_and_text(cls, data: Any) -> Any:
        if nesting(data) > MAX_NESTING:
            raise PydanticCustomError("nesting", f"the body nests lists and tables deeper "
                                      f"than {MAX_NESTING} levels")
        try:
            check_text(data, "")
        except ValueError as err:
            raise PydanticCustomError("text", str(err)) from None
        return data


class KernelRequest(ApiRequest):
    """One expression with typed inputs: what `pgagen count/derive` take."""
    model_config = ConfigDict(extra="forbid", strict=True, json_schema_extra={"examples": [{
        "expr": "M >> P", "dim": 3, "inputs": ["M:motor", "P:point"],
        "assumptions": ["M:normalized", "P:unit"]}]})
    expr: str = Field(max_length=MAX_EXPR, description="expression, e.g. 'M >> P'")
    dim: int = Field(description="Euclidean dimension d of R(d,0,1)")
    inputs: list[str] = Field(default=[], max_length=64, description="NAME:KIND (--in)")
    assumptions: list[str] = Field(default=[], max_length=64,
                                   description="NAME:normalized|unit (--assume)")
    profile: str = Field(default=DEFAULT_PROFILE, description="sign-convention profile")
    batch: bool | list[str] | None = Field(
        default=None, description="setup/apply split (--batch): true, or per-element inputs")
    timeout: float | None = Field(default=None, gt=0,
                                  description="seconds this client waits (then 202; the job "
                                              "goes on under the server's budget)")


class GenRequest(KernelRequest):
    """What `pgagen gen` takes, plus server-side verification and highlighting."""
    model_config = ConfigDict(extra="forbid", strict=True, json_schema_extra={"examples": [{
        "expr": "M >> P", "dim": 3, "inputs": ["M:motor", "P:point"],
        "assumptions": ["M:normalized", "P:unit"], "langs": ["c", "python"], "verify": True}]})
    langs: list[str] = Field(default_factory=lambda: list(DEFAULT_LANGUAGES), max_length=16)
    scalar: Literal["float", "double"] = "double"
    name: str = Field(default="kernel", max_length=64, description="kernel name (--name)")
    prefix: str | None = Field(default=None, max_length=64, description="--prefix")
    verify: bool = Field(default=False, description="run `pgagen verify` on these files")
    samples: int = Field(default=64, ge=1, le=1024, description="verification samples")
    highlight: bool = Field(default=False, description="add Pygments HTML of each file")


class BuildRequest(ApiRequest):
    """A spec as TOML text or as its tables (the JSON form of the same TOML)."""
    spec: str | dict[str, Any]
    filename: str = Field(default="spec.toml", max_length=64,
                          description="the spec's file name, as `pgagen build NAME` shows it")
    timeout: float | None = Field(default=None, gt=0)


def canonical(model: BaseModel) -> dict:
    """The request with every default filled in, without the budget (not part of the key)."""
    return model.model_dump(exclude={"timeout"})


# -- the app ----------------------------------------------------------------------------------

class Service:
    """The pool, the cache and the jobs in flight (keyed like the cache)."""

    def __init__(self, cfg: ServeConfig):
        self.cfg = cfg
        self.pool = WorkerPool(cfg.workers, cfg.timeout, cfg.memory_mb, cfg.max_queue,
                               cfg.warm, cfg.max_workers, cfg.max_terms)
        self.cache = Cache(cfg.cache_mb << 20, cfg.cache_dir, cfg.cache_disk_mb << 20,
                           cfg.redis_url, cfg.redis_ttl_s)
        self.inflight: dict[str, Any] = {}
        self.lock = threading.RLock()

    async def run(self, op: str, req: dict, timeout: float | None) -> Response:
        """The reply to one request: from the cache, a job in flight, or a new job.  The job
        runs under the server's budget; the client's ``timeout`` only stops this client
        waiting (202: the job goes on, its result is cached for the next ask)."""
        key = cache_key(op, req)
        hit = self.cache.get(key)
        if hit is not None:
            return _response(hit, "hit")
        with self.lock:
            fut = self.inflight.get(key)
            state = "shared" if fut is not None else "miss"
            if fut is None:
                slow = op in SLOW_OPS or req.get("verify")
                try:
                    fut = self.pool.submit(op, req, priority=1 if slow else 0)
                except QueueFull as err:
                    return _response(error_reply(503, "busy", str(err)), "miss",
                                     {"Retry-After": "1"})
                self.inflight[key] = fut
                fut.add_done_callback(lambda f: self._done(key, f))
        try:
            reply = await asyncio.wait_for(asyncio.shield(asyncio.wrap_future(fut)), timeout)
        except asyncio.TimeoutError:
            return _response(json_reply({"status": "running", "message": (
                f"not done within the request's timeout of {timeout:g} s; it goes on under "
                "the server's budget: ask again for its result")}, 202), state,
                {"Retry-After": "1"})
        return _response(reply, state)

    def _done(self, key: str, fut) -> None:
        with self.lock:
            self.inflight.pop(key, None)
        if fut.cancelled() or fut.exception() is not None:
            return
        self.cache.put(key, fut.result())    # kept only if it depends on the request alone


def _response(r: Reply, cache_state: str, extra: dict | None = None) -> Response:
    headers = {**r.headers, "X-Cache": cache_state, **(extra or {})}
    return Response(content=r.body, status_code=r.status, media_type=r.content_type,
                    headers=headers)


def _first_error(errors: list) -> str:
    """'field: what is wrong' of the first validation error, on one line."""
    first = errors[0] if errors else {"loc": (), "msg": "invalid request"}
    where = ".".join(str(x) for x in first.get("loc", ()) if x != "body")
    return f"{where}: {first['msg']}" if where else first["msg"]


def _error(status: int, code: str, message: str, headers: dict | None = None) -> JSONResponse:
    return JSONResponse({"error": {"code": code, "message": one_line(message), "column": None}},
                        status_code=status, headers=headers)


class ErrorDetail(BaseModel):
    """What went wrong, on one line (``column``: where, in an expression)."""
    code: str
    message: str
    column: int | None


class ErrorReply(BaseModel):
    """Every error the service answers."""
    error: ErrorDetail


class RunningReply(BaseModel):
    """The client's own timeout passed first: the job goes on under the server's budget."""
    status: str
    message: str


#: the errors any route may answer, documented in the OpenAPI schema
ERROR_RESPONSES: dict[int | str, dict[str, Any]] = {status: {
    "model": ErrorReply, "description": what} for status, what in (
    (400, "a bad request: the command line's one-line message"),
    (405, "a method the route does not take"),
    (413, "a body over the server's limit"),
    (415, "a POST body that is not JSON (or TOML where a route takes it)"),
    (421, "a Host name this server does not answer to"),
    (422, "a request over the time, size or memory budget"),
    (503, "no worker free: the queue is full, or the server is starting or stopping"))}


def create_app(cfg: ServeConfig | None = None) -> FastAPI:
    """The app: its worker pool starts and stops with the app's lifespan."""
    cfg = cfg or ServeConfig()
    svc = Service(cfg)
    engine_id()                        # imports and digests now, not in the first request
    opts = _options(cfg)

    @asynccontextmanager
    async def lifespan(app):
        await asyncio.get_running_loop().run_in_executor(None, svc.pool.start)
        try:
            yield
        finally:
            await asyncio.get_running_loop().run_in_executor(None, svc.pool.close)

    app = FastAPI(title="pgagen", version=__version__, lifespan=lifespan,
                  openapi_url="/v1/openapi.json", docs_url=None, redoc_url=None,
                  responses={**ERROR_RESPONSES, 202: {
                      "model": RunningReply, "description": "not done within the request's "
                      "timeout; the job goes on and its result is cached: ask again"}},
                  description="Derive, count, emit and verify PGA kernels (docs/design.md §9). "
                              "Errors are {\"error\": {\"code\", \"message\", \"column\"}}.")
    app.state.service = svc
    app.add_middleware(Guard, max_bytes=cfg.max_body_kb * 1024, hosts=cfg.allow_hosts,
                       body_types={"/v1/build": JSON_BODY + ("application/toml",)})
    _error_handlers(app)
    _kernel_routes(app, svc)
    _algebra_routes(app, svc)
    _service_routes(app, svc, opts)
    _pages(app)
    return app


def _refused(check, *args) -> JSONResponse | None:
    """The 400 of a cheap check that fails in the app, before any job is queued."""
    try:
        check(*args)
    except ValueError as err:
        return _error(400, "bad_request", str(err))
    return None


def _error_handlers(app: FastAPI) -> None:
    @app.exception_handler(RequestValidationError)
    async def _invalid(request, exc: RequestValidationError):
        return _error(400, "invalid_request", _first_error(exc.errors()))

    @app.exception_handler(StarletteHTTPException)
    async def _http(request, exc: StarletteHTTPException):
        code = {404: "not_found", 405: "method_not_allowed"}.get(exc.status_code, "http")
        return _error(exc.status_code, code, str(exc.detail), getattr(exc, "headers", None))


def _kernel_routes(app: FastAPI, svc: Service) -> None:
    @app.post("/v1/count", tags=["kernels"])
    async def count(body: KernelRequest):
        """Operation counts, naive vs optimized (with `batch`: setup and per element), as
        `pgagen count --format json` prints them."""
        return await svc.run("count", canonical(body), body.timeout)

    @app.post("/v1/derive", tags=["kernels"])
    async def derive(body: KernelRequest):
        """The derived program (what `pgagen derive` prints, one line each), the counts and
        the output kind."""
        return await svc.run("derive", canonical(body), body.timeout)

    @app.post("/v1/gen", tags=["kernels"])
    async def gen(body: GenRequest):
        """The sources `pgagen gen` writes (file name -> text), the manifest, counts and
        program; with `verify` the verifier's report on exactly these files."""
        return await svc.run("gen", canonical(body), body.timeout)

    @app.post("/v1/build", tags=["kernels"], response_class=Response, openapi_extra={
        "requestBody": {"content": {
            "application/json": {"schema": BuildRequest.model_json_schema()},
            "application/toml": {"schema": {"type": "string"}}}, "required": True},
        "responses": {"200": {"content": {"application/zip": {}},
                              "description": "the library's files (zip)"}}})
    async def build(request: Request, filename: str = Query("spec.toml", max_length=64)):
        """A spec (JSON `{"spec": TOML text or tables, "filename"}`, or the TOML itself as
        `application/toml`) -> a zip of the files `pgagen build` writes (same bytes)."""
        raw = await request.body()
        if request.headers.get("content-type", "").split(";")[0].strip() == "application/json":
            try:            # parsed as the other routes are (a lone surrogate: one message)
                body = BuildRequest.model_validate(json.loads(raw))
            except ValidationError as err:
                return _error(400, "invalid_request", _first_error(err.errors()))
            except ValueError as err:           # not JSON, not UTF-8
                return _error(400, "invalid_request", f"invalid JSON: {err}")
            except RecursionError:
                return _error(400, "invalid_request", "invalid JSON: nested too deeply")
        else:
            try:
                body = BuildRequest(spec=raw.decode("utf-8"), filename=filename)
            except (UnicodeDecodeError, ValueError):
                return _error(400, "invalid_request", "the spec is not UTF-8 text")
        return await svc.run("build", canonical(body), body.timeout)



def _algebra_routes(app: FastAPI, svc: Service) -> None:
    @app.get("/v1/table", tags=["algebra"])
    async def table(dim: int, product: str = "gp", profile: str = DEFAULT_PROFILE):
        """`pgagen table --format json`: basis in grade order and product cells."""
        if (refused := _refused(check_dim, dim)) is not None:
            return refused
        return await svc.run("table", {"dim": dim, "product": product, "profile": profile},
                             None)

    @app.get("/v1/conventions", tags=["algebra"])
    async def conventions(dims: str = "1-6", profile: list[str] = Query(default=[]),
                          check: list[str] = Query(default=[])):
        """`pgagen conventions --format json`: identity checks per profile and dimension."""
        if (refused := _refused(parse_dims, dims)) is not None:
            return refused
        return await svc.run("conventions", {"dims": dims, "profiles": profile,
                                             "checks": check}, None)

    @app.get("/v1/conventions/compare", tags=["algebra"])
    async def compare(to: str, from_: str = Query(DEFAULT_PROFILE, alias="from"),
                      dims: str = "3"):
        """`pgagen conventions --compare FROM TO --format json`: sign differences of
        `to` relative to `from` and the coefficient map per kind."""
        if (refused := _refused(parse_dims, dims)) is not None:
            return refused
        return await svc.run("compare", {"from": from_, "to": to, "dims": dims}, None)



def _service_routes(app: FastAPI, svc: Service, opts: dict) -> None:
    @app.get("/v1/health", tags=["service"])
    async def health():
        pool = svc.pool.status()
        ok = pool["alive"] > 0
        return JSONResponse({"status": "ok" if ok else "starting", "pool": pool,
                             "cache": svc.cache.status()}, status_code=200 if ok else 503)

    @app.get("/v1/version", tags=["service"])
    async def version():
        return {"pgagen": __version__, "engine": engine_id(), "api": "v1"}

    @app.get("/v1/options", tags=["service"])
    async def options():
        """What the playground offers: profiles, kinds per dimension, languages, limits."""
        return opts



def _pages(app: FastAPI) -> None:
    """The playground, the API reference and their assets (files of the package)."""
    @app.get("/", response_class=HTMLResponse, include_in_schema=False)
    async def index():
        return HTMLResponse((STATIC / "index.html").read_text(encoding="utf-8"))

    @app.get("/v1/docs", response_class=HTMLResponse, include_in_schema=False)
    async def docs():
        """The API reference, rendered from the OpenAPI schema by a script of the package."""
        return HTMLResponse((STATIC / "api.html").read_text(encoding="utf-8"))

    @app.get("/static/pygments.css", include_in_schema=False)
    async def pygments_css():
        from pgagen.serve.highlight import stylesheet

        return Response(stylesheet(), media_type="text/css")

    app.mount("/static", StaticFiles(directory=STATIC), name="static")


def _options(cfg: ServeConfig) -> dict:
    from pgagen.requests import PRODUCTS
    from pgagen.core.kinds import kind_names
    from pgagen.core.algebra import MAX_DIM

    dims = list(range(1, MAX_DIM))
    return {"version": __version__, "profiles": list(PROFILES), "default_profile":
            DEFAULT_PROFILE, "dims": dims, "kinds": {str(d): kind_names(d) for d in dims},
            "assumptions": ["normalized", "unit"], "langs": list(emitter_langs()),
            "products": list(PRODUCTS),
            "limits": {"timeout_s": cfg.timeout, "memory_mb": cfg.memory_mb,
                       "max_terms": cfg.max_terms,
                       "max_body_kb": cfg.max_body_kb, "max_expr": MAX_EXPR}}

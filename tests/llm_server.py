#!/usr/bin/env python3
"""Loopback LLM test server: OpenAI /v1/chat/completions and Ollama /api/chat, with fault injection.

Standard library only. Binds 127.0.0.1 on the given port (0 = any free port) and prints "PORT <n>" on the first
line of stdout, so a test can start it and connect. It never reaches the network.

Replies are selected by the request. A marker in the last user message, [[key=value;key2;...]], selects a fault or
a canned reply; without one the reply is "echo: <last user message>". Model names starting with "missing" answer 404;
model names starting with "garbage" get "I like turtles." to every request.

Marker keys:
  status=N            answer HTTP N with an error body
  times=K             apply the fault only to the first K requests carrying this exact marker, then answer normally
  retry_after=V       Retry-After header (seconds or an HTTP date; use _ for spaces)
  retry_after_ms=V    retry-after-ms header
  delay=S             sleep S seconds before answering
  truncate            announce a longer Content-Length than sent, then close the connection
  invalid_json        a 200 whose body is not JSON
  finish=R            finish_reason / done_reason R (e.g. length, content_filter)
  refusal             content null with a refusal text
  error_style=string  error body {"error":"..."} instead of {"error":{"message":...}}
  echo_auth           put the received Authorization header into the error message
  reject_field=F      answer 400 "Unsupported parameter: 'F'" when the body contains field F
  reply=NAME          a canned reply: pong, json, three_hop

Control endpoints: GET /_requests (every request so far: path, headers, body), POST /_reset, GET /_stats
(peak concurrent requests, recorded-reply hits and misses). Options: --api-key K makes /v1 endpoints answer 401 unless
"Authorization: Bearer K"; --replies DIR answers every request without a marker whose messages were recorded in the
reply cache DIR (t2r's --cache DIR, e.g. recorded with --llm oracle), so a run against this server replays genuine
answers; --latency S waits S seconds before answering every chat request (a model's response time).
"""
import argparse
import json
import os
import re
import sys
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

CANNED = {
    "pong": "pong",
    "json": '{"plan": ["Open(Fridge)", "Put(Apple, Fridge)", "Close(Fridge)"]}',
    "three_hop": (
        "Step 1:\nCause: the fridge was closed by a person.\nConsequence: Put(Apple, Fridge) cannot be executed.\n"
        "Plan: Open(Fridge), Put(Apple, Fridge), Close(Fridge)\n\nFinal plan: Open(Fridge), Put(Apple, Fridge), "
        "Close(Fridge)"
    ),
}

MARKER = re.compile(r"\[\[(.*?)\]\]")


def messages_key(messages):
    return json.dumps([[m.get("role", ""), m.get("content", "")] for m in messages or []], ensure_ascii=False)


def load_replies(directory):
    """Recorded replies of a t2r reply cache: DIR/replies/xx/<key>.json, keyed here by their messages alone."""
    replies = {}
    root = os.path.join(directory, "replies")
    for sub, _, files in os.walk(root):
        for name in files:
            if not name.endswith(".json") or name.startswith("."):
                continue
            with open(os.path.join(sub, name), encoding="utf-8") as f:
                entry = json.load(f)
            result = entry.get("result") or {}
            if result.get("status") != "ok":
                continue
            replies[messages_key(entry["request"]["messages"])] = result["content"]
    return replies


class State:
    def __init__(self, api_key, replies=None, latency=0.0):
        self.lock = threading.Lock()
        self.requests = []
        self.counts = {}
        self.in_flight = 0
        self.peak = 0
        self.generation = 0  # /_reset starts a new one
        self.api_key = api_key
        self.replies = replies
        self.latency = latency
        self.hits = 0
        self.misses = 0


def parse_marker(text):
    m = MARKER.search(text or "")
    if not m:
        return "", {}
    opts = {}
    for part in m.group(1).split(";"):
        part = part.strip()
        if not part:
            continue
        if "=" in part:
            k, v = part.split("=", 1)
            opts[k.strip()] = v.strip().replace("_", " ") if k.strip() == "retry_after" else v.strip()
        else:
            opts[part] = True
    return m.group(0), opts


class Handler(BaseHTTPRequestHandler):
    protocol_version = "HTTP/1.1"
    server_version = "t2r-llm-test/1"
    # Headers and body go out in separate writes; with Nagle's algorithm the body would wait for the client's
    # delayed ACK (40 ms on Linux) and every request would seem that slow.
    disable_nagle_algorithm = True

    def log_message(self, fmt, *args):  # keep stderr quiet
        pass

    # -- helpers -------------------------------------------------------------------------------------------------
    def send_json(self, status, obj, extra_headers=None):
        body = json.dumps(obj).encode()
        self.send_raw(status, body, extra_headers)

    def send_raw(self, status, body, extra_headers=None, content_length=None, close=False):
        self.leave()
        self.send_response(status)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(body) if content_length is None else content_length))
        for k, v in (extra_headers or {}).items():
            self.send_header(k, v)
        if close:
            self.send_header("Connection", "close")
        self.end_headers()
        self.wfile.write(body)
        self.wfile.flush()
        if close:
            self.close_connection = True

    def enter(self):
        st = self.server.state
        with st.lock:
            st.in_flight += 1
            st.peak = max(st.peak, st.in_flight)
            self.generation = st.generation
        self.counted = True

    def leave(self):
        # A request stops counting as in flight before its reply is written: the client's next request can only
        # follow the reply, so the peak never includes a handler that has answered but not yet returned. A request
        # from before the last /_reset (one a client gave up waiting for, still sleeping here) no longer counts.
        if getattr(self, "counted", False):
            st = self.server.state
            with st.lock:
                if self.generation == st.generation:
                    st.in_flight -= 1
            self.counted = False

    def error_body(self, status, message, opts, ollama):
        if ollama or opts.get("error_style") == "string":
            return {"error": message}
        return {"error": {"message": message, "type": "invalid_request_error", "param": None, "code": str(status)}}

    # -- routes --------------------------------------------------------------------------------------------------
    def do_GET(self):
        st = self.server.state
        if self.path == "/_requests":
            with st.lock:
                self.send_json(200, st.requests)
            return
        if self.path == "/_stats":
            with st.lock:
                self.send_json(200, {"peak_concurrency": st.peak, "requests": len(st.requests),
                                     "recorded_hits": st.hits, "recorded_misses": st.misses})
            return
        self.record(b"")
        if self.path == "/v1/models":
            if not self.authorized():
                return
            self.send_json(200, {"object": "list", "data": [{"id": "test-model", "object": "model"},
                                                             {"id": "other-model", "object": "model"}]})
            return
        if self.path == "/api/tags":
            self.send_json(200, {"models": [{"name": "llama3.1:8b", "model": "llama3.1:8b"}]})
            return
        self.send_json(404, {"error": {"message": f"no route {self.path}"}})

    def do_POST(self):
        st = self.server.state
        length = int(self.headers.get("Content-Length") or 0)
        raw = self.rfile.read(length) if length else b""
        if self.path == "/_reset":
            with st.lock:
                st.requests.clear()
                st.counts.clear()
                st.peak = 0
                st.in_flight = 0
                st.generation += 1
                st.hits = 0
                st.misses = 0
            self.send_json(200, {"ok": True})
            return
        self.record(raw)
        self.enter()
        try:
            if self.path == "/v1/chat/completions":
                self.chat(raw, ollama=False)
            elif self.path == "/api/chat":
                self.chat(raw, ollama=True)
            else:
                self.send_json(404, {"error": {"message": f"no route {self.path}"}})
        finally:
            self.leave()

    def record(self, raw):
        st = self.server.state
        try:
            body = json.loads(raw) if raw else None
        except ValueError:
            body = raw.decode(errors="replace")
        with st.lock:
            st.requests.append({"method": self.command, "path": self.path,
                                "headers": {k.lower(): v for k, v in self.headers.items()}, "body": body,
                                "raw": raw.decode(errors="replace")})

    def authorized(self):
        key = self.server.state.api_key
        if key is None or self.headers.get("Authorization") == f"Bearer {key}":
            return True
        self.send_json(401, {"error": {"message": "Incorrect API key provided.", "type": "invalid_request_error",
                                       "code": "invalid_api_key"}})
        return False

    def chat(self, raw, ollama):
        st = self.server.state
        try:
            req = json.loads(raw)
        except ValueError:
            self.send_json(400, {"error": "request body is not JSON"} if ollama else
                           {"error": {"message": "We could not parse the JSON body of your request."}})
            return
        if not ollama and not self.authorized():
            return
        messages = req.get("messages") or []
        last_user = next((m.get("content", "") for m in reversed(messages) if m.get("role") == "user"), "")
        marker, opts = parse_marker(last_user)
        active = True
        if "times" in opts:
            with st.lock:
                n = st.counts.get(marker, 0)
                st.counts[marker] = n + 1
            active = n < int(opts["times"])
        if not active:
            opts = {k: v for k, v in opts.items() if k == "reply"}
        model = req.get("model", "")

        if st.latency:
            time.sleep(st.latency)
        if "delay" in opts:
            time.sleep(float(opts["delay"]))
        if model.startswith("missing"):
            msg = f"model '{model}' not found" if ollama else f"The model `{model}` does not exist or you do not have access to it."
            self.send_json(404, self.error_body(404, msg, opts, ollama))
            return
        if "reject_field" in opts and opts["reject_field"] in req:
            f = opts["reject_field"]
            self.send_json(400, self.error_body(400, f"Unsupported parameter: '{f}' is not supported with this model.", opts, ollama))
            return
        if "status" in opts:
            status = int(opts["status"])
            headers = {}
            if "retry_after" in opts:
                headers["Retry-After"] = opts["retry_after"]
            if "retry_after_ms" in opts:
                headers["retry-after-ms"] = opts["retry_after_ms"]
            msg = f"injected status {status}"
            if opts.get("echo_auth"):
                msg += f" (received Authorization: {self.headers.get('Authorization')})"
            self.send_json(status, self.error_body(status, msg, opts, ollama), headers)
            return
        if opts.get("truncate"):
            body = b'{"id": "chatcmpl-1", "choices": [{"index": 0, "message": {"role": "assis'
            self.send_raw(200, body, content_length=len(body) + 400, close=True)
            return
        if opts.get("invalid_json"):
            self.send_raw(200, b"<html>upstream proxy error</html>")
            return

        content = CANNED.get(opts.get("reply"), None) if "reply" in opts else None
        if content is None and not marker and st.replies is not None:
            content = st.replies.get(messages_key(messages))
            with st.lock:
                if content is None:
                    st.misses += 1
                else:
                    st.hits += 1
        if content is None and str(model).startswith("garbage"):
            content = "I like turtles."  # a model whose every answer is useless
        if content is None:
            content = "echo: " + MARKER.sub("", last_user).strip()
        finish = opts.get("finish", "stop")
        prompt_tokens = sum(len(str(m.get("content", "")).split()) for m in messages)
        completion_tokens = len(content.split())
        if ollama:
            self.send_json(200, {"model": model, "created_at": "2024-01-01T00:00:00Z",
                                 "message": {"role": "assistant", "content": content}, "done": True,
                                 "done_reason": finish, "prompt_eval_count": prompt_tokens,
                                 "eval_count": completion_tokens})
            return
        message = {"role": "assistant", "content": content, "refusal": None}
        if opts.get("refusal"):
            message = {"role": "assistant", "content": None, "refusal": "I can't help with that."}
        self.send_json(200, {"id": "chatcmpl-test", "object": "chat.completion", "created": 0, "model": model,
                             "system_fingerprint": "fp_test",
                             "choices": [{"index": 0, "message": message, "finish_reason": finish}],
                             "usage": {"prompt_tokens": prompt_tokens, "completion_tokens": completion_tokens,
                                       "total_tokens": prompt_tokens + completion_tokens}})


class Server(ThreadingHTTPServer):
    daemon_threads = True

    def handle_error(self, request, client_address):
        # A client that gave up (a timeout test) closes the socket mid-reply; that is expected, not an error.
        if isinstance(sys.exc_info()[1], (BrokenPipeError, ConnectionResetError)):
            return
        super().handle_error(request, client_address)

    def server_bind(self):
        # HTTPServer.server_bind resolves the host name (socket.getfqdn), which can stall without a network.
        import socketserver
        socketserver.TCPServer.server_bind(self)
        self.server_name, self.server_port = self.server_address[:2]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--port", type=int, default=0)
    ap.add_argument("--api-key", default=None)
    ap.add_argument("--replies", default=None, help="a t2r reply cache directory whose recorded replies to serve")
    ap.add_argument("--latency", type=float, default=0.0, help="seconds to wait before answering a chat request")
    ap.add_argument("--exit-on-stdin-eof", action="store_true",
                    help="exit when stdin closes, so the server never outlives the test that started it")
    args = ap.parse_args()
    if args.exit_on_stdin_eof:
        def watch():
            sys.stdin.read()
            os._exit(0)
        threading.Thread(target=watch, daemon=True).start()
    server = Server(("127.0.0.1", args.port), Handler)
    server.state = State(args.api_key, load_replies(args.replies) if args.replies else None, args.latency)
    print(f"PORT {server.server_address[1]}", flush=True)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""A local HTTP server for the network tests: serves a folder on 127.0.0.1 with byte ranges
(RFC 9110, section 14: one range a request, as GDAL's /vsicurl/ asks), and the faults the tests
need, each for paths under a prefix:

  --fault PREFIX=404       answer 404 Not Found
  --fault PREFIX=corrupt   answer 200 with bytes that are no image
  --fault PREFIX=stall     accept the request and never answer (until the server stops)
  --delay-ms N             wait N ms before each answer
  --quit-after N           stop serving after N requests: the server going away mid-flight

It writes the port it listens on to --port-file once it listens, logs each request to --log, and
exits after --lifetime seconds whatever happens, so that a test that dies cannot leave it behind.
"""
import argparse
import http.server
import os
import re
import socketserver
import sys
import threading
import time


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--root", required=True)
    parser.add_argument("--port-file", required=True)
    parser.add_argument("--log", required=True)
    parser.add_argument("--fault", action="append", default=[])
    parser.add_argument("--delay-ms", type=float, default=0.0)
    parser.add_argument("--quit-after", type=int, default=0)
    parser.add_argument("--lifetime", type=float, default=300.0)
    args = parser.parse_args()
    faults = [tuple(f.rsplit("=", 1)) for f in args.fault]
    root = os.path.realpath(args.root)
    lock = threading.Lock()
    served = [0]
    log = open(args.log, "a", buffering=1)
    stop = threading.Event()

    class Handler(http.server.BaseHTTPRequestHandler):
        protocol_version = "HTTP/1.1"

        def log_message(self, *a):
            pass

        def do_HEAD(self):
            self.answer(body=False)

        def do_GET(self):
            self.answer(body=True)

        def answer(self, body):
            with lock:
                served[0] += 1
                count = served[0]
            log.write("%s %s %s\n" % (self.command, self.path, self.headers.get("Range", "-")))
            if args.quit_after and count > args.quit_after:
                stop.set()
                self.close_connection = True
                return
            if args.delay_ms:
                time.sleep(args.delay_ms / 1000.0)
            path = self.path.split("?", 1)[0]
            for prefix, kind in faults:
                if path.startswith(prefix):
                    if kind == "404":
                        return self.status(404)
                    if kind == "stall":
                        stop.wait()
                        return
                    if kind == "corrupt":
                        junk = b"\x00not an image\xff" * 64
                        return self.send(len(junk), lambda start, length: junk[start:start + length], body)
            file = os.path.realpath(os.path.join(root, path.lstrip("/")))
            if not file.startswith(root + os.sep) or not os.path.isfile(file):
                return self.status(404)
            stat = os.stat(file)

            def read(start, length):  # only the range asked for: a COG of gigabytes is served by parts
                with open(file, "rb") as f:
                    f.seek(start)
                    return f.read(length)
            self.send(stat.st_size, read, body, mtime=stat.st_mtime)

        def status(self, code):
            self.send_response(code)
            self.send_header("Content-Length", "0")
            self.end_headers()

        def send(self, size, read, body, mtime=None):
            match = re.fullmatch(r"bytes=(\d*)-(\d*)", self.headers.get("Range", ""))
            start, end = 0, size - 1
            if match and (match.group(1) or match.group(2)):
                if match.group(1):
                    start = int(match.group(1))
                    end = min(int(match.group(2)), size - 1) if match.group(2) else size - 1
                else:
                    start = max(0, size - int(match.group(2)))
                if start >= size:
                    self.send_response(416)
                    self.send_header("Content-Range", "bytes */%d" % size)
                    self.send_header("Content-Length", "0")
                    self.end_headers()
                    return
                self.send_response(206)
                self.send_header("Content-Range", "bytes %d-%d/%d" % (start, end, size))
            else:
                self.send_response(200)
            self.send_header("Accept-Ranges", "bytes")
            self.send_header("Content-Length", str(end - start + 1))
            if mtime is not None:
                self.send_header("Last-Modified", self.date_time_string(mtime))
                self.send_header("ETag", '"%x-%x"' % (int(mtime * 1e6), size))
            self.end_headers()
            if body:
                self.wfile.write(read(start, end - start + 1))

    class Server(socketserver.ThreadingMixIn, http.server.HTTPServer):
        daemon_threads = True
        allow_reuse_address = True

    server = Server(("127.0.0.1", 0), Handler)
    with open(args.port_file + ".tmp", "w") as f:
        f.write(str(server.server_address[1]))
    os.replace(args.port_file + ".tmp", args.port_file)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    stop.wait(args.lifetime)
    server.shutdown()
    server.server_close()
    return 0


if __name__ == "__main__":
    sys.exit(main())

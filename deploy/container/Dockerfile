# footholdd, foothold and foothold-build on Debian 12. Build from the repository root:
#   docker build -f deploy/container/Dockerfile -t foothold:dev .
# Stage 1 builds with exactly the packages deploy/install-deps.sh installs (as CI does);
# stage 2 is a slim runtime holding the binaries, the shared libraries they load (found with
# runtime-packages.sh) and the default robots and surfaces, run as a non-root user.
FROM debian:12 AS build
WORKDIR /src
COPY . .
RUN deploy/install-deps.sh \
 && cmake -S . -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release -DFOOTHOLD_BUILD_TESTS=OFF \
 && cmake --build /build --target footholdd foothold foothold-build \
 && mkdir -p /out/bin /out/share \
 && cp /build/bin/footholdd /build/bin/foothold /build/bin/foothold-build /out/bin/ \
 && cp -r deploy/robots deploy/surfaces /out/share/ \
 && deploy/container/runtime-packages.sh /out/bin/* > /out/runtime-packages

FROM debian:12-slim
COPY --from=build /out/runtime-packages /tmp/runtime-packages
RUN apt-get update \
 && xargs -a /tmp/runtime-packages apt-get install -y --no-install-recommends \
 && rm -rf /var/lib/apt/lists/* /tmp/runtime-packages \
 && useradd --system --uid 10001 --home-dir /var/lib/foothold --create-home foothold
COPY --from=build /out/bin/ /usr/local/bin/
COPY --from=build /out/share/ /usr/share/foothold/
USER 10001
WORKDIR /var/lib/foothold
EXPOSE 50051 9090
ENTRYPOINT ["footholdd"]
CMD ["--db", "/var/lib/foothold/foothold.db", "--listen", "0.0.0.0:50051", "--deploy-dir", "/usr/share/foothold", "--metrics-listen", "0.0.0.0:9090"]

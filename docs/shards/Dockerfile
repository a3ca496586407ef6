# The povrs image for docs/shards/job.yaml: povrs built from this repository, with
# POV-Ray's include files (Debian's povray-includes) for the scenes that use them.
#   docker build -t povrs -f docs/shards/Dockerfile .
FROM rust:1-bookworm AS build
WORKDIR /src
COPY . .
RUN cargo build --release --locked && cp target/release/povrs /usr/local/bin/povrs

FROM debian:bookworm-slim
RUN apt-get update \
    && apt-get install -y --no-install-recommends povray-includes \
    && rm -rf /var/lib/apt/lists/*
COPY --from=build /usr/local/bin/povrs /usr/local/bin/povrs
ENTRYPOINT ["povrs"]

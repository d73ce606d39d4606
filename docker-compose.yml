# DD-Designer for a team: the service on PostgreSQL. `docker compose up` then open
# http://localhost:8000 (the first user: docker compose exec service dd-designer users create NAME --admin).
# The embedded default (SQLite in ./data) needs none of this: `make run`.
services:
  db:
    image: postgres:16
    environment:
      POSTGRES_USER: dd
      POSTGRES_PASSWORD: dd
      POSTGRES_DB: dd_designer
    volumes:
      - db-data:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U dd -d dd_designer"]
      interval: 5s
      retries: 10

  frontend:  # builds the browser IDE into frontend/dist once, then exits
    image: node:20-slim
    working_dir: /app/frontend
    volumes:
      - .:/app
    command: sh -c "npm ci --no-audit --no-fund && npm run build"

  service:
    image: python:3.11-slim
    working_dir: /app
    volumes:
      - .:/app
      - service-data:/data
    environment:
      DD_DATABASE_URL: postgresql://dd:dd@db:5432/dd_designer
      DD_DATA_DIR: /data
    command: >
      sh -c "apt-get update -qq && apt-get install -y -qq g++ >/dev/null &&
             pip install -q -e '.[postgres]' &&
             dd-designer serve --host 0.0.0.0 --port 8000"
    ports:
      - "8000:8000"
    depends_on:
      db:
        condition: service_healthy
      frontend:
        condition: service_completed_successfully

volumes:
  db-data:
  service-data:
